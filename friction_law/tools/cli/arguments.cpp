#include "cli/arguments.hpp"
#include "cli/program_name.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/runtime/json_limits.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace friction_law::cli {
namespace {

using friction_law::format_number;

double parse_number(const std::string& name, const std::string& text, const std::string& origin) {
  const auto v = parse_whole_number(text);
  if (!v) throw UsageError("invalid --" + name + " = '" + text + "'" + origin + ": expected a number");
  return *v;
}

} // namespace

std::optional<double> parse_whole_number(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used == 0 || used != text.size()) return std::nullopt;
  return v;
}

bool NumberRange::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string NumberRange::describe() const {
  const bool no_lo = std::isinf(lo), no_hi = std::isinf(hi);
  if (no_lo && no_hi) return "any finite number";
  if (no_hi) return std::string("finite and ") + (lo_open ? "> " : ">= ") + format_number(lo);
  if (no_lo) return std::string("finite and ") + (hi_open ? "< " : "<= ") + format_number(hi);
  return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
}

Arguments::Arguments(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {
  add_text("config", "JSON file with option values (keys without the leading dashes)");
  add_flag("json", "print the result as JSON (SI units) instead of a table");
}

void Arguments::add_number(const std::string& name, const std::string& unit, const std::string& help, NumberRange range,
                           std::optional<double> default_value) {
  Option o{Kind::number, unit, help, range, {}, std::nullopt};
  if (default_value) {
    std::ostringstream out;
    out.precision(17);
    out << *default_value;
    o.value = out.str();
  }
  options_[name] = o;
  order_.push_back(name);
}

void Arguments::add_choice(const std::string& name, const std::string& help, std::vector<std::string> choices,
                           std::string default_value) {
  options_[name] = Option{Kind::choice, "", help, {}, std::move(choices), std::move(default_value)};
  order_.push_back(name);
}

void Arguments::add_text(const std::string& name, const std::string& help, std::optional<std::string> default_value) {
  options_[name] = Option{Kind::text, "", help, {}, {}, std::move(default_value)};
  order_.push_back(name);
}

void Arguments::add_flag(const std::string& name, const std::string& help) {
  options_[name] = Option{Kind::flag, "", help, {}, {}, std::string("false")};
  order_.push_back(name);
}

void Arguments::use_config_as_input(const std::string& help) {
  config_holds_options_ = false;
  options_["config"].help = help;
}

void Arguments::assign(const std::string& name, const std::string& value, const std::string& origin) {
  auto it = options_.find(name);
  if (it == options_.end() || (name == "config" && config_holds_options_))
    throw UsageError("unknown option --" + name + origin + " for '" + command_ + "' (see --help)");
  Option& o = it->second;
  switch (o.kind) {
  case Kind::number: {
    const double v = parse_number(name, value, origin);
    if (!o.range.contains(v))
      throw UsageError("invalid --" + name + " = " + value + origin + ": valid range is " + o.range.describe() +
                       (o.unit.empty() ? "" : " (" + o.unit + ")"));
    break;
  }
  case Kind::choice: {
    bool known = false;
    std::string list;
    for (const auto& c : o.choices) {
      known = known || c == value;
      list += (list.empty() ? "" : "|") + c;
    }
    if (!known) throw UsageError("invalid --" + name + " = '" + value + "'" + origin + ": valid values are " + list);
    break;
  }
  case Kind::flag:
    if (value != "true" && value != "false")
      throw UsageError("invalid --" + name + " = '" + value + "'" + origin + ": expected true or false");
    break;
  case Kind::text: break;
  }
  o.value = value;
}

void Arguments::load_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text;
  if (!in || !runtime::read_json_text(in, text)) throw UsageError("cannot read --config file '" + path + "'");
  if (const std::string why = runtime::json_limits_violation(text); !why.empty())
    throw UsageError("malformed --config file '" + path + "': the text " + why);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError("malformed --config file '" + path + "': " + e.what());
  }
  if (!doc.is_object()) throw UsageError("malformed --config file '" + path + "': expected a JSON object");
  const std::string origin = " (from " + path + ")";
  for (const auto& [key, value] : doc.items()) {
    std::string text;
    if (value.is_string())
      text = value.get<std::string>();
    else if (value.is_boolean())
      text = value.get<bool>() ? "true" : "false";
    else if (value.is_number()) {
      std::ostringstream out;
      out.precision(17);
      out << value.get<double>();
      text = out.str();
    } else
      throw UsageError("malformed --config file '" + path + "': key '" + key + "' must be a number, string or boolean");
    assign(key, text, origin);
  }
}

bool Arguments::parse(std::span<const std::string> args) {
  std::vector<std::pair<std::string, std::string>> given;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << help();
      return false;
    }
    if (a.rfind("--", 0) != 0 || a.size() == 2) throw UsageError("unexpected argument '" + a + "' (see --help)");
    std::string name = a.substr(2), value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    } else {
      auto it = options_.find(name);
      if (it == options_.end()) throw UsageError("unknown option --" + name + " for '" + command_ + "' (see --help)");
      if (it->second.kind == Kind::flag)
        value = "true";
      else if (i + 1 < args.size())
        value = args[++i];
      else
        throw UsageError("option --" + name + " needs a value");
    }
    given.emplace_back(name, value);
  }
  // The config file first, so that the command line overrides it.
  for (const auto& [name, value] : given)
    if (name == "config" && config_holds_options_) load_config(value);
  for (const auto& [name, value] : given)
    if (name != "config" || !config_holds_options_) assign(name, value, "");
  return true;
}

const Arguments::Option& Arguments::option(const std::string& name) const {
  auto it = options_.find(name);
  if (it == options_.end()) throw std::logic_error("option --" + name + " was never declared");
  return it->second;
}

bool Arguments::has(const std::string& name) const { return option(name).value.has_value(); }

double Arguments::number(const std::string& name) const {
  const Option& o = option(name);
  if (!o.value) throw UsageError("option --" + name + " is required");
  return std::stod(*o.value);
}

const std::string& Arguments::text(const std::string& name) const {
  const Option& o = option(name);
  if (!o.value) throw UsageError("option --" + name + " is required");
  return *o.value;
}

bool Arguments::flag(const std::string& name) const { return option(name).value == "true"; }

std::string Arguments::help() const {
  std::ostringstream out;
  out << "usage: " << program_name() << " " << command_ << " [options]\n\n" << summary_ << "\n\noptions:\n";
  for (const auto& name : order_) {
    const Option& o = options_.at(name);
    std::string left = "  --" + name;
    if (o.kind == Kind::number) left += " <" + (o.unit.empty() ? std::string("number") : o.unit) + ">";
    if (o.kind == Kind::text) left += " <text>";
    if (o.kind == Kind::choice) {
      std::string list;
      for (const auto& c : o.choices) list += (list.empty() ? "" : "|") + c;
      left += " " + list;
    }
    out << left << std::string(left.size() < 34 ? 34 - left.size() : 1, ' ') << o.help;
    if (o.kind == Kind::number) out << "; " << o.range.describe();
    if (o.value && o.kind != Kind::flag) out << " [default " << *o.value << "]";
    out << "\n";
  }
  return out.str();
}

} // namespace friction_law::cli
