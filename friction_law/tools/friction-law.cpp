// static-friction (alias friction-law): the command-line tool over the static friction models (one subcommand per stage).
#include "cli/command.hpp"
#include "cli/program_name.hpp"

#include <array>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

using friction_law::cli::Command;

constexpr std::array commands{
    // Material and interface data (thesis ch. 3)
    Command{"fit-relaxation", "fit the SLS (eq. 4.15) to a relaxation curve CSV",
            friction_law::cli::run_fit_relaxation},
    Command{"wlf", "WLF time-temperature shift (eq. 3.2-3.5)", friction_law::cli::run_wlf},
    Command{"surface-energy", "solid surface free energy from contact angles (3.3)",
            friction_law::cli::run_surface_energy},
    Command{"work-of-adhesion", "work of adhesion W12 from surface energies (eq. 3.8, 3.9)",
            friction_law::cli::run_work_of_adhesion},
    Command{"adhesion-map", "Tabor/Maugis parameters and adhesion regime (4.1.1)", friction_law::cli::run_adhesion_map},
    // Contact models (ch. 4-5)
    Command{"asperity", "static friction of one viscoelastic asperity on a rigid flat (ch. 4)",
            friction_law::cli::run_asperity},
    Command{"surface", "generate, analyze or convert rough-surface height maps (3.4-3.5)",
            friction_law::cli::run_surface},
    Command{"contact", "static friction of a rough surface on a rigid flat (ch. 5)", friction_law::cli::run_contact},
    // Fitted laws (ch. 7)
    Command{"sweep", "resumable sweep over p_n, R_a and E with random surfaces (ch. 7)", friction_law::cli::run_sweep},
    Command{"fit", "power laws F_s(p_n, R_a, E) and delta_l(p_n, R_a, E) from sweep results",
            friction_law::cli::run_fit},
    Command{"accuracy", "error of each law kind against the direct model at random points",
            friction_law::cli::run_accuracy},
    Command{"eval", "evaluate a law file: mu_s, tau_s, delta_l and d/dp_n at one point (ch. 7)",
            friction_law::cli::run_eval},
    Command{"table", "export a law file on a pressure grid as CSV for solvers without hooks (ch. 7)",
            friction_law::cli::run_table},
};

void print_usage(std::ostream& out) {
  const std::string& name = friction_law::cli::program_name();
  out << "usage: " << name << " <command> [options]   (" << name << " <command> --help for details)\n\ncommands:\n";
  for (const auto& c : commands)
    out << "  " << c.name << std::string(22 - std::strlen(c.name), ' ') << c.summary << "\n";
}

} // namespace

int main(int argc, char** argv) {
  if (argc > 0) friction_law::cli::set_program_name(argv[0]);
  if (argc < 2) {
    print_usage(std::cerr);
    return friction_law::cli::exit_bad_input;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return friction_law::cli::exit_ok;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : commands)
    if (name == c.name) return c.run(args);
  const std::string& program = friction_law::cli::program_name();
  std::cerr << program << ": unknown command '" << name << "' (see " << program << " --help)\n";
  return friction_law::cli::exit_bad_input;
}
