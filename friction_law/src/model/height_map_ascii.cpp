// Plain ASCII matrix format (see height_map_io.hpp and docs/theory/rough-surfaces.md).
#include "friction_law/model/height_map_io.hpp"

#include "height_map_text.hpp"

#include <istream>
#include <ostream>

namespace friction_law::model {
namespace {

using namespace text_io;

struct AsciiHeader {
  std::optional<double> dx, dy;
  double z_factor = 1.0;
  std::optional<double> nx, ny;
  std::map<std::string, std::string> metadata;
};

void read_header_entry(AsciiHeader& h, const std::string& key, const std::string& value, const std::string& source,
                       std::size_t line) {
  if (key == "dx")
    h.dx = length_with_unit(value, key, source, line);
  else if (key == "dy")
    h.dy = length_with_unit(value, key, source, line);
  else if (key == "units")
    h.z_factor = unit_factor(value, "units", source, line);
  else if (key == "nx" || key == "ny") {
    const auto v = parse_double(value);
    if (!v || *v < 1 || *v != std::floor(*v)) fail(source, line, key + " = '" + value + "' must be an integer >= 1");
    (key == "nx" ? h.nx : h.ny) = *v;
  } else if (key.rfind("meta.", 0) == 0) {
    if (!valid_metadata_key(key.substr(5)))
      fail(source, line, "metadata key '" + key + "' must match meta.[A-Za-z0-9_.-]+");
    check_metadata_value(value, key, source, line);
    h.metadata[key.substr(5)] = value;
  }
  // Any other "key = value" comment is free text and ignored.
}

HeightMap read_matrix(std::istream& in, const std::string& source) {
  AsciiHeader h;
  std::vector<double> z;
  std::size_t nx = 0, ny = 0, line_no = 0, first_row_line = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      if (ny > 0) continue; // comments after the data started are ignored
      if (const auto e = header_entry(t)) read_header_entry(h, e->first, e->second, source, line_no);
      continue;
    }
    const auto fields = split_fields(t);
    if (fields.empty()) fail(source, line_no, "row holds separators but no values");
    if (ny == 0) {
      nx = fields.size();
      first_row_line = line_no;
    } else if (fields.size() != nx) {
      fail(source, line_no,
           "row has " + std::to_string(fields.size()) + " values, but the first row (line " +
               std::to_string(first_row_line) + ") has " + std::to_string(nx));
    }
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const auto v = parse_double(fields[k]);
      if (!v) fail(source, line_no, "value " + std::to_string(k + 1) + " '" + fields[k] + "' is not a finite number");
      z.push_back(*v * h.z_factor);
    }
    ++ny;
  }
  if (in.bad()) fail(source, line_no, "read error");
  if (!h.dx) fail(source, line_no, "missing header line '# dx = <spacing> [m|mm|um|nm]'");
  if (!h.dy) fail(source, line_no, "missing header line '# dy = <spacing> [m|mm|um|nm]'");
  if (ny == 0) fail(source, line_no, "no data rows");
  if (h.nx && *h.nx != static_cast<double>(nx))
    fail(source, line_no,
         "header says nx = " + format_number(*h.nx) + " but rows have " + std::to_string(nx) + " values");
  if (h.ny && *h.ny != static_cast<double>(ny))
    fail(source, line_no,
         "header says ny = " + format_number(*h.ny) + " but the file has " + std::to_string(ny) + " rows (truncated?)");
  HeightMap map = checked_map(nx, ny, *h.dx, *h.dy, std::move(z), source);
  for (const auto& [k, v] : h.metadata) map.set_metadata(k, v);
  return map;
}

} // namespace

HeightMap read_ascii_matrix(std::istream& in, const std::string& source) {
  return as_file_error(source, [&] { return read_matrix(in, source); });
}

void write_ascii_matrix(const HeightMap& map, std::ostream& out) {
  out << "# static-friction height map (ASCII matrix: ny rows of nx heights, row j = y index j)\n"
      << "# nx = " << map.nx() << "\n# ny = " << map.ny() << "\n"
      << "# dx = " << format_number(map.dx()) << " m\n# dy = " << format_number(map.dy()) << " m\n"
      << "# units = m\n";
  for (const auto& [k, v] : map.metadata()) out << "# meta." << k << " = " << v << "\n";
  for (std::size_t j = 0; j < map.ny(); ++j) {
    for (std::size_t i = 0; i < map.nx(); ++i) out << (i ? " " : "") << format_number(map(i, j));
    out << "\n";
  }
}

} // namespace friction_law::model
