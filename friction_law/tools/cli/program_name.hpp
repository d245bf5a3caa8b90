#pragma once
// The name the tool was started as: `static-friction`, or its alias `friction-law`. Messages and
// usage lines use it, so that what a user reads matches what they typed.
#include <string>
#include <string_view>

namespace friction_law::cli {

// The file name of argv[0] (without its directory); "static-friction" before it is set or when empty.
const std::string& program_name();
void set_program_name(std::string_view argv0);

} // namespace friction_law::cli
