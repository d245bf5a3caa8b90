#pragma once
// Loading a friction law file through the public C API (friction_law/friction_law.h), as an
// outside FE code does: the demo links libstatic_friction.so and nothing of the runtime's C++.
#include "friction_law/friction_law.h"

#include <memory>
#include <stdexcept>
#include <string>

namespace fe_demo::contact {

struct LawDeleter {
  void operator()(friction_law_law* law) const noexcept { friction_law_free(law); }
};
// Owns a loaded law; the handle is immutable, so one may be shared by all quadrature points
// and threads.
using LawHandle = std::unique_ptr<friction_law_law, LawDeleter>;

// A law file that cannot be read or breaks the schema, or a library of another ABI version.
// The message names the file and carries the C API's message.
class LawLoadError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Loads the law file at `path`. With with_limiting_displacement = false the file's "delta_l"
// entry is removed before loading (for every kind; for a Coulomb law this means "none"), so
// the law defines no limiting displacement and the stick/slip update uses
// friction_law_contact::delta_min as its regularisation instead: the thesis's own FE run
// (§7.2), which used mu_s only. Throws LawLoadError.
LawHandle load_law(const std::string& path, bool with_limiting_displacement = true);

} // namespace fe_demo::contact
