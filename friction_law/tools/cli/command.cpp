#include "cli/command.hpp"
#include "cli/program_name.hpp"

#include "friction_law/model/input_error.hpp"

#include <iostream>

namespace friction_law::cli {

int execute(Arguments& arguments, std::span<const std::string> args,
            const std::function<Report(const Arguments&)>& compute) {
  try {
    if (!arguments.parse(args)) return exit_ok;
    const Report report = compute(arguments);
    report.print(std::cout, arguments.flag("json"));
    return exit_ok;
  } catch (const UsageError& e) {
    std::cerr << program_name() << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const InputError& e) {
    std::cerr << program_name() << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << program_name() << ": error: " << e.what() << "\n";
    return exit_failure;
  }
}

} // namespace friction_law::cli
