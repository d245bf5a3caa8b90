#include "cli/program_name.hpp"

namespace friction_law::cli {

namespace {
std::string& stored_name() {
  static std::string name = "static-friction";
  return name;
}
} // namespace

const std::string& program_name() { return stored_name(); }

void set_program_name(std::string_view argv0) {
  const std::size_t slash = argv0.find_last_of('/');
  const std::string_view base = slash == std::string_view::npos ? argv0 : argv0.substr(slash + 1);
  if (!base.empty()) stored_name() = std::string(base);
}

} // namespace friction_law::cli
