#pragma once
// Command-line options for the friction-law subcommands: "--name value" pairs, boolean flags,
// and an optional "--config FILE" (a JSON object with the same names, without the dashes).
// Options given on the command line override the config file. Every number is checked against
// its valid range here, so a bad input is reported with the option name the user typed.
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace friction_law::cli {

// Bad command line or config file: the tool prints the message on one line and exits with 2.
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The number that the whole text spells ("1e-3", "nan"), or nothing ("1e-3x", "", "abc").
std::optional<double> parse_whole_number(const std::string& text);

struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  static NumberRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static NumberRange non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static NumberRange closed(double lo, double hi) { return {lo, hi, false, false}; }
  static NumberRange open(double lo, double hi) { return {lo, hi, true, true}; }
  bool contains(double v) const;
  std::string describe() const;
};

class Arguments {
public:
  Arguments(std::string command, std::string summary);

  // Declarations. A number without a default is optional: check has() before number().
  void add_number(const std::string& name, const std::string& unit, const std::string& help, NumberRange range,
                  std::optional<double> default_value = std::nullopt);
  void add_choice(const std::string& name, const std::string& help, std::vector<std::string> choices,
                  std::string default_value);
  void add_text(const std::string& name, const std::string& help,
                std::optional<std::string> default_value = std::nullopt);
  void add_flag(const std::string& name, const std::string& help);
  // For commands whose --config is their input (a sweep configuration) rather than option values.
  void use_config_as_input(const std::string& help);

  // Parses argv-style arguments (without the command name). Throws UsageError.
  // Returns false when --help was asked for (the help text is printed to stdout).
  bool parse(std::span<const std::string> args);

  bool has(const std::string& name) const;
  double number(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  bool flag(const std::string& name) const;
  std::string help() const;

private:
  enum class Kind { number, choice, text, flag };
  struct Option {
    Kind kind;
    std::string unit, help;
    NumberRange range;
    std::vector<std::string> choices;
    std::optional<std::string> value; // kept as text until read, so config and argv share one path
  };
  void assign(const std::string& name, const std::string& value, const std::string& origin);
  void load_config(const std::string& path);
  const Option& option(const std::string& name) const;

  std::string command_, summary_;
  bool config_holds_options_ = true;
  std::vector<std::string> order_;
  std::map<std::string, Option> options_;
};

} // namespace friction_law::cli
