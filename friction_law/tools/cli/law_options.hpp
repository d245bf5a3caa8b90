#pragma once
// Options shared by the subcommands that evaluate a law file (eval, table): --law and --policy.
#include "cli/arguments.hpp"

#include "friction_law/runtime/law.hpp"

#include <string>

namespace friction_law::cli {

void declare_law_options(Arguments& a);
// Loads --law; a malformed file becomes a UsageError (exit 2) naming the file and the field.
runtime::Law load_law(const Arguments& a);
// The same for a law file named otherwise (accuracy --law-files).
runtime::Law load_law_file(const std::string& path);
// --policy if given, else the law file's default.
runtime::OutOfRangePolicy policy_of(const Arguments& a, const runtime::Law& law);
// One line for an evaluation without values: names the option, its value and the valid range.
std::string evaluation_failure(const runtime::Law& law, const runtime::Evaluation& e, double p, double ra, double E);

} // namespace friction_law::cli
