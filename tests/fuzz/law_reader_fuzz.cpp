// The law-file reader through the C API, as a solver loads a file: friction_law_load_string and
// friction_law_load_file on the same bytes must agree on the status, and a loaded law must give
// finite values (or a failure status) at the corners, centre and outside of its box.
#include "fuzz_invariants.hpp"

#include "friction_law/friction_law.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace {

std::string scratch_file() { return "/tmp/static_friction_law_fuzz_" + std::to_string(::getpid()) + ".json"; }

void check_evaluation(const friction_law_law* law, double p, double r, double e) {
  for (int policy : {FRICTION_LAW_POLICY_DEFAULT, FRICTION_LAW_POLICY_CLAMP, FRICTION_LAW_POLICY_EXTRAPOLATE,
                     FRICTION_LAW_POLICY_ERROR}) {
    friction_law_evaluation v;
    const int status = friction_law_evaluate(law, p, r, e, policy, &v, nullptr);
    fuzz::require(status == v.status, "the returned status is the evaluation's status");
    if (status >= 0)
      fuzz::require(fuzz::all_finite({v.mu_s, v.tau_s, v.delta_l, v.dmu_dp, v.dtau_dp, v.ddelta_dp}) &&
                        v.tau_s >= 0.0 && v.delta_l >= 0.0,
                    "a success status carries finite values, tau_s >= 0 and delta_l >= 0");
  }
}

void check_law(const friction_law_law* law) {
  friction_law_description d;
  fuzz::require(friction_law_describe(law, &d) == FRICTION_LAW_OK, "a loaded law describes itself");
  for (double p : {0.0, d.p_n.min, d.p_n.max, 0.5 * d.p_n.min, 2.0 * d.p_n.max})
    for (double r : {d.R_a.min, d.R_a.max, 0.5 * d.R_a.min})
      for (double e : {d.E.min, std::sqrt(d.E.min) * std::sqrt(d.E.max), 2.0 * d.E.max}) check_evaluation(law, p, r, e);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  char message[512];
  friction_law_law* from_string = nullptr;
  const int s = friction_law_load_string(text, size, "fuzz", &from_string, message, sizeof message);
  fuzz::require((s == FRICTION_LAW_OK) == (from_string != nullptr), "a handle exactly when the status is ok");
  fuzz::require(s == FRICTION_LAW_OK || s == FRICTION_LAW_LAW_FILE_ERROR, "a bad text is a law-file error");
  fuzz::require(s == FRICTION_LAW_OK || message[0] != '\0', "a failed load says why");
  if (from_string != nullptr) check_law(from_string);
  friction_law_free(from_string);

  const std::string path = scratch_file();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    const bool written = std::fwrite(data, 1, size, f) == size;
    if (std::fclose(f) == 0 && written) {
      friction_law_law* from_file = nullptr;
      const int sf = friction_law_load_file(path.c_str(), &from_file, message, sizeof message);
      fuzz::require(sf == s, "the file and the string load to the same status");
      friction_law_free(from_file);
    }
  }
  return 0;
}
