#pragma once
#include <stdexcept>

namespace fe_demo::solver {

// Thrown for a scene file that cannot be used; the message names the key (or line) and the value.
class SceneError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Thrown when a result file cannot be written (a full disk, no permission); nothing half-written
// is left under the file's name.
class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace fe_demo::solver
