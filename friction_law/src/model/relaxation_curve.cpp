#include "friction_law/model/relaxation_curve.hpp"

#include "friction_law/model/input_error.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

namespace friction_law::model {
namespace {

struct Unit {
  std::string_view name;
  double to_si;
};
// Matched case-insensitively, so "mpa" is read as MPa (milli-pascal makes no sense for rubber).
constexpr std::array time_units{Unit{"s", 1.0}, Unit{"ms", 1e-3}, Unit{"min", 60.0}, Unit{"h", 3600.0}};
constexpr std::array modulus_units{Unit{"pa", 1.0},    Unit{"kpa", 1e3},    Unit{"mpa", 1e6},  Unit{"gpa", 1e9},
                                   Unit{"n/m^2", 1.0}, Unit{"n/mm^2", 1e6}, Unit{"n/m2", 1.0}, Unit{"n/mm2", 1e6}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  for (;;) {
    const auto comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

// The whole field must be a number; from_chars neither skips a prefix nor allows trailing text.
std::optional<double> parse_double(std::string_view field) {
  double v = 0.0;
  const auto* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, v);
  if (field.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

template <std::size_t N> std::optional<double> lookup(const std::array<Unit, N>& units, std::string_view name) {
  const std::string key = lower(trim(name));
  for (const auto& u : units)
    if (key == u.name) return u.to_si;
  return std::nullopt;
}

template <std::size_t N> std::string unit_list(const std::array<Unit, N>& units) {
  std::string list;
  for (const auto& u : units) list += (list.empty() ? "" : ", ") + std::string(u.name);
  return list;
}

// Unit declared in a header field: a trailing "[unit]" or "(unit)" must be known (a bracket inside
// the name, as in "psi(t)", is not a unit); a "_suffix" counts only when it is a known unit
// (otherwise it is part of the column name and SI is assumed).
template <std::size_t N>
double header_unit(std::string_view field, const std::array<Unit, N>& units, const std::string& column,
                   const std::string& file, std::size_t line) {
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    const auto a = field.rfind(open);
    if (a == std::string_view::npos || field.back() != close) continue;
    const std::string_view name = field.substr(a + 1, field.size() - a - 2);
    if (auto f = lookup(units, name)) return *f;
    throw DataFileError(file, line,
                        "unknown " + column + " unit '" + std::string(name) +
                            "' in header (accepted: " + unit_list(units) + ")");
  }
  if (const auto u = field.rfind('_'); u != std::string_view::npos)
    if (auto f = lookup(units, field.substr(u + 1))) return *f;
  return 1.0;
}

struct Scale {
  double time = 1.0, modulus = 1.0;
};

double parse_value(std::string_view field, const char* column, const std::string& file, std::size_t line) {
  if (field.empty()) throw DataFileError(file, line, std::string("empty ") + column + " field (truncated line?)");
  const auto v = parse_double(field);
  if (!v) throw DataFileError(file, line, std::string(column) + " '" + std::string(field) + "' is not a number");
  if (!std::isfinite(*v))
    throw DataFileError(file, line, std::string(column) + " '" + std::string(field) + "' is not finite");
  return *v;
}

void append_row(RelaxationCurve& curve, std::vector<std::size_t>& lines, const std::vector<std::string_view>& fields,
                Scale scale, const std::string& file, std::size_t line) {
  const double t = parse_value(fields[0], "time", file, line) * scale.time;
  const double psi = parse_value(fields[1], "modulus", file, line) * scale.modulus;
  if (t < 0.0) throw DataFileError(file, line, "time " + std::string(fields[0]) + " is negative (expected >= 0)");
  if (!(psi > 0.0))
    throw DataFileError(file, line, "modulus " + std::string(fields[1]) + " is not positive (expected > 0)");
  if (!curve.time.empty() && !(t > curve.time.back()))
    throw DataFileError(file, line,
                        "time " + std::string(fields[0]) + " is not greater than the time on line " +
                            std::to_string(lines.back()) + " (times must increase strictly)");
  curve.time.push_back(t);
  curve.modulus.push_back(psi);
  lines.push_back(line);
}

// Built with a stream: GCC 12 reports a false -Wrestrict on the equivalent chain of string '+'.
std::string located_message(const std::string& file, std::size_t line, const std::string& problem) {
  std::ostringstream out;
  out << file;
  if (line) out << ':' << line;
  out << ": " << problem;
  return out.str();
}

} // namespace

DataFileError::DataFileError(std::string file, std::size_t line, const std::string& problem)
    : std::invalid_argument(located_message(file, line, problem)), file_(std::move(file)), line_(line) {}

RelaxationCurve read_relaxation_csv(std::istream& in, const std::string& source_name) {
  RelaxationCurve curve;
  std::vector<std::size_t> lines; // source line of each sample, for the monotonicity message
  Scale scale;
  bool first = true;
  std::string raw;
  for (std::size_t line = 1; std::getline(in, raw); ++line) {
    std::string_view text(raw);
    text = trim(text.substr(0, text.find('#')));
    if (text.empty()) continue;
    const auto fields = split_fields(text);
    if (fields.size() != 2)
      throw DataFileError(source_name, line,
                          "expected 2 columns (time, modulus), found " + std::to_string(fields.size()));
    const bool header = first && !parse_double(fields[0]);
    first = false;
    if (header) {
      scale.time = header_unit(fields[0], time_units, "time", source_name, line);
      scale.modulus = header_unit(fields[1], modulus_units, "modulus", source_name, line);
      continue;
    }
    append_row(curve, lines, fields, scale, source_name, line);
  }
  if (in.bad()) throw DataFileError(source_name, 0, "read error");
  if (curve.size() == 0) throw DataFileError(source_name, 0, "no data rows (expected lines 'time, modulus')");
  return curve;
}

RelaxationCurve read_relaxation_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw DataFileError(file.string(), 0, "cannot open file for reading");
  return read_relaxation_csv(in, file.string());
}

void validate_relaxation_curve(const RelaxationCurve& curve) {
  if (curve.modulus.size() != curve.time.size())
    throw InputError("number of modulus samples", static_cast<double>(curve.modulus.size()),
                     "equal to the number of time samples (" + std::to_string(curve.time.size()) + ")");
  for (std::size_t i = 0; i < curve.size(); ++i) {
    std::string index = std::to_string(i); // "[i]" built by insert: "[" + std::string&& trips GCC 12's -Wrestrict
    index.insert(index.begin(), '[');
    index.push_back(']');
    require_non_negative("relaxation curve time" + index, curve.time[i]);
    require_positive("relaxation curve modulus" + index, curve.modulus[i]);
    if (i > 0 && !(curve.time[i] > curve.time[i - 1]))
      throw InputError("relaxation curve time" + index, curve.time[i],
                       "> previous time " + std::to_string(curve.time[i - 1]) + " s (strictly increasing)");
  }
}

} // namespace friction_law::model
