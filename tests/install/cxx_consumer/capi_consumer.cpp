// Evaluates an installed law file through the C API of the installed libstatic_friction.so:
// one line per pressure, mu_s tau_s delta_l with 17 significant digits (exact round trip).
#include <friction_law/friction_law.h>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc < 5) return std::fprintf(stderr, "usage: capi_consumer LAW_NAME R_a E p...\n"), 2;
  if (friction_law_abi_version() != FRICTION_LAW_ABI_VERSION) return std::fprintf(stderr, "ABI mismatch\n"), 1;
  const std::string path = std::string(LAWS_DIR) + "/" + argv[1];
  friction_law_law* law = nullptr;
  char error[512];
  if (friction_law_load_file(path.c_str(), &law, error, sizeof error) != FRICTION_LAW_OK)
    return std::fprintf(stderr, "%s\n", error), 1;
  const double R_a = std::strtod(argv[2], nullptr), E = std::strtod(argv[3], nullptr);
  for (int i = 4; i < argc; ++i) {
    friction_law_evaluation e;
    if (friction_law_evaluate(law, std::strtod(argv[i], nullptr), R_a, E, FRICTION_LAW_POLICY_DEFAULT, &e, nullptr) < 0)
      return std::fprintf(stderr, "%s\n", friction_law_status_name(e.status)), 1;
    std::printf("%.17g %.17g %.17g\n", e.mu_s, e.tau_s, e.delta_l);
  }
  friction_law_free(law);
  return 0;
}
