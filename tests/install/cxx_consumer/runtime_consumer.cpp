// The same evaluations through the installed C++ runtime (static_friction::runtime).
#include <friction_law/runtime/law.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  if (argc < 5) return std::fprintf(stderr, "usage: runtime_consumer LAW_NAME R_a E p...\n"), 2;
  try {
    const auto law = friction_law::runtime::Law::from_file(std::string(LAWS_DIR) + "/" + argv[1]);
    const double R_a = std::strtod(argv[2], nullptr), E = std::strtod(argv[3], nullptr);
    for (int i = 4; i < argc; ++i) {
      const auto e = law.evaluate(std::strtod(argv[i], nullptr), R_a, E);
      std::printf("%.17g %.17g %.17g\n", e.mu_s, e.tau_s, e.delta_l);
    }
  } catch (const std::exception& e) {
    return std::fprintf(stderr, "%s\n", e.what()), 1;
  }
  return 0;
}
