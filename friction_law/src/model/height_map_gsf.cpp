// Gwyddion Simple Field (.gsf) 1.0: "Gwyddion Simple Field 1.0\n", then "Key = Value\n" lines,
// then 1–4 NUL bytes so that the header length is a multiple of 4, then XRes·YRes little-endian
// IEEE float32 values, row by row (x fastest), in ZUnits.
#include "friction_law/model/height_map_io.hpp"

#include "height_map_text.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <istream>
#include <iterator>
#include <ostream>

namespace friction_law::model {
namespace {

using namespace text_io;

constexpr const char* magic = "Gwyddion Simple Field 1.0";

struct GsfHeader {
  std::map<std::string, std::string> entries; // key → value, as written
  std::map<std::string, std::size_t> lines;   // key → header line number
};

GsfHeader parse_header(const std::string& text, const std::string& source) {
  GsfHeader h;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (trim(line) != magic)
    fail(source, 1, "not a Gwyddion Simple Field file: first line must be '" + std::string(magic) + "'");
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty()) continue;
    const auto eq = t.find('=');
    if (eq == std::string::npos) fail(source, line_no, "header line '" + t + "' is not 'Key = Value'");
    const std::string key = trim(t.substr(0, eq));
    if (key.empty()) fail(source, line_no, "header line '" + t + "' has an empty key");
    h.entries[key] = trim(t.substr(eq + 1));
    h.lines[key] = line_no;
  }
  return h;
}

std::size_t required_count(const GsfHeader& h, const std::string& key, const std::string& source) {
  const auto it = h.entries.find(key);
  if (it == h.entries.end()) throw HeightMapFileError(source + ": missing required header key " + key);
  const auto v = parse_double(it->second);
  if (!v || *v < 1 || *v != std::floor(*v) || *v > 1e8)
    fail(source, h.lines.at(key), key + " = '" + it->second + "' must be an integer in [1, 1e8]");
  return static_cast<std::size_t>(*v);
}

double required_length(const GsfHeader& h, const std::string& key, const std::string& source) {
  const auto it = h.entries.find(key);
  if (it == h.entries.end()) throw HeightMapFileError(source + ": missing required header key " + key);
  const auto v = parse_double(it->second);
  if (!v || !(*v > 0.0)) fail(source, h.lines.at(key), key + " = '" + it->second + "' must be a finite number > 0");
  return *v;
}

double unit_of(const GsfHeader& h, const std::string& key, const std::string& source) {
  const auto it = h.entries.find(key);
  if (it == h.entries.end()) return 1.0; // Gwyddion's default unit is the metre
  return unit_factor(it->second, key, source, h.lines.at(key));
}

void copy_metadata(const GsfHeader& h, HeightMap& map, double xy_factor, const std::string& source) {
  static const char* const known[] = {"XRes",   "YRes",    "XReal",   "YReal", "XYUnits",
                                      "ZUnits", "XOffset", "YOffset", "Title"};
  for (const auto& [key, value] : h.entries) {
    if (std::find(std::begin(known), std::end(known), key) != std::end(known)) continue;
    const std::string name = key.rfind("meta.", 0) == 0 ? key.substr(5) : "gsf." + key;
    if (!valid_metadata_key(name)) fail(source, h.lines.at(key), "header key '" + key + "' is not a valid identifier");
    check_metadata_value(value, key, source, h.lines.at(key));
    map.set_metadata(name, value);
  }
  if (const auto it = h.entries.find("Title"); it != h.entries.end()) {
    check_metadata_value(it->second, "Title", source, h.lines.at("Title"));
    map.set_metadata("title", it->second);
  }
  for (const auto& [key, name] : {std::pair{"XOffset", "x_offset"}, std::pair{"YOffset", "y_offset"}}) {
    const auto it = h.entries.find(key);
    if (it == h.entries.end()) continue;
    const auto v = parse_double(it->second);
    if (!v) fail(source, h.lines.at(key), std::string(key) + " = '" + it->second + "' is not a finite number");
    map.set_metadata(name, *v * xy_factor);
  }
}

float float_from_le(const unsigned char* p) {
  const std::uint32_t u = static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
                          static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  return std::bit_cast<float>(u);
}

void float_to_le(float f, char* p) {
  const std::uint32_t u = std::bit_cast<std::uint32_t>(f);
  for (int b = 0; b < 4; ++b) p[b] = static_cast<char>((u >> (8 * b)) & 0xFFu);
}

HeightMap read_field(std::istream& in, const std::string& source) {
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw HeightMapFileError(source + ": read error");
  const std::size_t nul = bytes.find('\0');
  if (nul == std::string::npos)
    throw HeightMapFileError(source + ": truncated GSF file: no NUL byte ends the text header");
  const GsfHeader h = parse_header(bytes.substr(0, nul), source);
  const std::size_t data_offset = (nul / 4 + 1) * 4; // 1–4 NULs pad the header to a multiple of 4
  if (bytes.size() < data_offset || bytes.find_first_not_of('\0', nul) < data_offset)
    throw HeightMapFileError(source + ": malformed GSF header padding: expected NUL bytes up to offset " +
                             std::to_string(data_offset));
  const std::size_t nx = required_count(h, "XRes", source), ny = required_count(h, "YRes", source);
  const double xy = unit_of(h, "XYUnits", source), zf = unit_of(h, "ZUnits", source);
  const double lx = required_length(h, "XReal", source) * xy, ly = required_length(h, "YReal", source) * xy;
  const std::size_t expected = 4 * nx * ny, found = bytes.size() - data_offset;
  if (found != expected)
    throw HeightMapFileError(source + ": " + (found < expected ? "truncated" : "oversized") +
                             " GSF data: XRes·YRes = " + std::to_string(nx) + "·" + std::to_string(ny) +
                             " float32 values need " + std::to_string(expected) + " bytes after the header, found " +
                             std::to_string(found));
  std::vector<double> z(nx * ny);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + data_offset);
  for (std::size_t k = 0; k < z.size(); ++k) {
    const float f = float_from_le(data + 4 * k);
    if (!std::isfinite(f))
      throw HeightMapFileError(source + ": GSF data value " + std::to_string(k) + " (x index " +
                               std::to_string(k % nx) + ", y index " + std::to_string(k / nx) + ") is not finite");
    z[k] = static_cast<double>(f) * zf;
  }
  HeightMap map = checked_map(nx, ny, lx / static_cast<double>(nx), ly / static_cast<double>(ny), std::move(z), source);
  copy_metadata(h, map, xy, source);
  return map;
}

} // namespace

HeightMap read_gsf(std::istream& in, const std::string& source) {
  return as_file_error(source, [&] { return read_field(in, source); });
}

void write_gsf(const HeightMap& map, std::ostream& out) {
  std::ostringstream header;
  header << magic << "\n"
         << "XRes = " << map.nx() << "\nYRes = " << map.ny() << "\n"
         << "XReal = " << format_number(map.length_x()) << "\nYReal = " << format_number(map.length_y()) << "\n";
  if (const auto x0 = map.metadata_number("x_offset")) header << "XOffset = " << format_number(*x0) << "\n";
  if (const auto y0 = map.metadata_number("y_offset")) header << "YOffset = " << format_number(*y0) << "\n";
  if (const auto it = map.metadata().find("title"); it != map.metadata().end())
    header << "Title = " << it->second << "\n";
  header << "XYUnits = m\nZUnits = m\n";
  for (const auto& [k, v] : map.metadata())
    if (k != "title" && k != "x_offset" && k != "y_offset") header << "meta." << k << " = " << v << "\n";
  std::string text = header.str();
  text.append(4 - text.size() % 4, '\0'); // 1–4 NULs
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  std::vector<char> data(4 * map.size());
  const auto z = map.heights();
  // float32 is the format's precision: heights are rounded to the nearest float here.
  for (std::size_t k = 0; k < z.size(); ++k) {
    const float f = static_cast<float>(z[k]);
    if (!std::isfinite(f)) throw HeightMapFileError("height " + format_number(z[k]) + " m does not fit a GSF float32");
    float_to_le(f, data.data() + 4 * k);
  }
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
}

} // namespace friction_law::model
