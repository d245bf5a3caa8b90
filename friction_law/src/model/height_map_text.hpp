#pragma once
// Internal helpers shared by the text readers (ASCII matrix, XYZ): tokenising, strict number
// parsing, "key = value [unit]" header lines and uniform error messages.
#include "friction_law/model/height_map_io.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace friction_law::model::text_io {

[[noreturn]] inline void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw HeightMapFileError(source + ":" + std::to_string(line) + ": " + what);
}

// Shortest text that reads back to the same double (std::to_chars round-trip guarantee).
inline std::string format_number(double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// The whole token must be a finite number (strtod in the "C" locale the program runs in).
inline std::optional<double> parse_double(const std::string& token) {
  if (token.empty()) return std::nullopt;
  const char* begin = token.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Fields separated by blanks, tabs or commas (so CSV exports read too).
inline std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string current;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
      if (!current.empty()) fields.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) fields.push_back(std::move(current));
  return fields;
}

// "# key = value" → (key, value); nullopt for plain comments.
inline std::optional<std::pair<std::string, std::string>> header_entry(const std::string& line) {
  const std::string body = trim(line.substr(1));
  const auto eq = body.find('=');
  if (eq == std::string::npos) return std::nullopt;
  std::string key = trim(body.substr(0, eq));
  if (key.empty() || key.find(' ') != std::string::npos) return std::nullopt;
  return std::make_pair(std::move(key), trim(body.substr(eq + 1)));
}

// A metadata value must be one line of text (HeightMap::set_metadata): checked where the line
// number is known, so the error names it.
inline void check_metadata_value(const std::string& value, const std::string& key, const std::string& source,
                                 std::size_t line) {
  if (value.find_first_of(std::string("\r\n\0", 3)) != std::string::npos)
    fail(source, line, "the value of '" + key + "' holds a carriage return, line feed or NUL byte (one line of text)");
}

// The map of a reader, with the grid checked as a file's content: spacings > 0 after the unit
// conversion (a tiny value times 1e-9 underflows to 0) and extents nx·dx, ny·dy finite.
inline HeightMap checked_map(std::size_t nx, std::size_t ny, double dx, double dy, std::vector<double> z,
                             const std::string& source) {
  const auto check = [&](const char* name, std::size_t n, double d) {
    if (!(std::isfinite(d) && d > 0.0))
      throw HeightMapFileError(source + ": grid spacing " + name + " = " + format_number(d) +
                               " m after unit conversion (must be a finite number > 0)");
    if (!std::isfinite(static_cast<double>(n) * d))
      throw HeightMapFileError(source + ": grid extent " + std::to_string(n) + " × " + format_number(d) + " m along " +
                               name + " overflows a double");
  };
  check("dx", nx, dx);
  check("dy", ny, dy);
  return HeightMap(nx, ny, dx, dy, std::move(z));
}

// Runs a reader so that it fails with HeightMapFileError only: a model-side InputError or
// std::invalid_argument escaping a reader is a malformed file all the same, reported with its name.
template <class Read> HeightMap as_file_error(const std::string& source, const Read& read) {
  try {
    return read();
  } catch (const HeightMapFileError&) {
    throw;
  } catch (const std::invalid_argument& e) { // InputError derives from it
    throw HeightMapFileError(source + ": " + e.what());
  } catch (const std::length_error& e) {
    throw HeightMapFileError(source + ": " + e.what());
  }
}

// "1e-6 m" → 1e-6 (metres). A missing unit means metres.
inline double length_with_unit(const std::string& value, const std::string& key, const std::string& source,
                               std::size_t line) {
  const auto fields = split_fields(value);
  if (fields.empty() || fields.size() > 2) fail(source, line, key + " must be '<number> [unit]', got '" + value + "'");
  const auto v = parse_double(fields[0]);
  if (!v) fail(source, line, key + " = '" + fields[0] + "' is not a finite number");
  double factor = 1.0;
  if (fields.size() == 2) {
    const auto f = length_unit_factor(fields[1]);
    if (!f) fail(source, line, "unknown unit '" + fields[1] + "' for " + key + " (valid: m, mm, um, nm)");
    factor = *f;
  }
  if (!(*v > 0.0)) fail(source, line, key + " = " + fields[0] + " must be > 0");
  if (!(*v * factor > 0.0)) fail(source, line, key + " = '" + value + "' is below the smallest double once in metres");
  return *v * factor;
}

inline double unit_factor(const std::string& value, const std::string& key, const std::string& source,
                          std::size_t line) {
  const auto f = length_unit_factor(trim(value));
  if (!f) fail(source, line, "unknown " + key + " '" + value + "' (valid: m, mm, um, nm)");
  return *f;
}

} // namespace friction_law::model::text_io
