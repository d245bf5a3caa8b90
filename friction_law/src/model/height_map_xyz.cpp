// XYZ column format: one "x y z" point per line on a regular grid, in any order.
#include "friction_law/model/height_map_io.hpp"

#include "height_map_text.hpp"

#include <algorithm>
#include <istream>
#include <ostream>

namespace friction_law::model {
namespace {

using namespace text_io;

struct Point {
  double x, y, z;
  std::size_t line;
};

// The grid along one axis: distinct coordinate values must be equally spaced. Values closer than
// 1e-6 of the mean spacing count as equal (text exports round coordinates).
struct Axis {
  double origin = 0.0, spacing = 0.0;
  std::size_t count = 0;
};

Axis detect_axis(std::vector<double> values, const char* name, const std::string& source) {
  std::sort(values.begin(), values.end());
  const double range = values.back() - values.front();
  if (!std::isfinite(range))
    throw HeightMapFileError(source + ": " + name + " coordinates from " + format_number(values.front()) + " to " +
                             format_number(values.back()) + " m span more than the largest double");
  if (!(range > 0.0))
    throw HeightMapFileError(source + ": inconsistent XYZ grid: all points have the same " + name +
                             " (need at least 2 grid columns)");
  // Count distinct values with a tolerance relative to the full range, then check equal spacing.
  const double merge = 1e-9 * range;
  std::vector<double> distinct{values.front()};
  for (double v : values)
    if (v - distinct.back() > merge) distinct.push_back(v);
  Axis a{distinct.front(), range / static_cast<double>(distinct.size() - 1), distinct.size()};
  for (std::size_t k = 0; k < distinct.size(); ++k) {
    const double expected = a.origin + static_cast<double>(k) * a.spacing;
    if (std::abs(distinct[k] - expected) > 1e-6 * a.spacing)
      throw HeightMapFileError(source + ": inconsistent XYZ grid: " + name + " values are not equally spaced (" +
                               format_number(distinct[k]) + " where a regular grid of " + std::to_string(a.count) +
                               " columns has " + format_number(expected) + ")");
  }
  return a;
}

std::size_t grid_index(double v, const Axis& a) {
  return static_cast<std::size_t>(std::llround((v - a.origin) / a.spacing));
}

struct XyzHeader {
  double xy_factor = 1.0, z_factor = 1.0;
  std::map<std::string, std::string> metadata;
};

void read_header_entry(XyzHeader& h, const std::string& key, const std::string& value, const std::string& source,
                       std::size_t line) {
  if (key == "units")
    h.xy_factor = h.z_factor = unit_factor(value, "units", source, line);
  else if (key == "xy_units")
    h.xy_factor = unit_factor(value, "xy_units", source, line);
  else if (key == "z_units")
    h.z_factor = unit_factor(value, "z_units", source, line);
  else if (key.rfind("meta.", 0) == 0) {
    if (!valid_metadata_key(key.substr(5)))
      fail(source, line, "metadata key '" + key + "' must match meta.[A-Za-z0-9_.-]+");
    check_metadata_value(value, key, source, line);
    h.metadata[key.substr(5)] = value;
  }
}

std::vector<Point> read_points(std::istream& in, const std::string& source, XyzHeader& h) {
  std::vector<Point> points;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      if (!points.empty()) continue;
      if (const auto e = header_entry(t)) read_header_entry(h, e->first, e->second, source, line_no);
      continue;
    }
    const auto f = split_fields(t);
    if (f.size() != 3) fail(source, line_no, "expected 3 columns 'x y z', found " + std::to_string(f.size()));
    double xyz[3];
    for (int c = 0; c < 3; ++c) {
      const auto v = parse_double(f[static_cast<std::size_t>(c)]);
      if (!v)
        fail(source, line_no,
             std::string("column ") + "xyz"[c] + " '" + f[static_cast<std::size_t>(c)] + "' is not a finite number");
      xyz[c] = *v;
    }
    points.push_back({xyz[0] * h.xy_factor, xyz[1] * h.xy_factor, xyz[2] * h.z_factor, line_no});
  }
  if (in.bad()) fail(source, line_no, "read error");
  if (points.size() < 4)
    fail(source, line_no, "need at least 4 points (a 2 × 2 grid), found " + std::to_string(points.size()));
  return points;
}

HeightMap read_columns(std::istream& in, const std::string& source) {
  XyzHeader h;
  const std::vector<Point> points = read_points(in, source, h);
  std::vector<double> xs, ys;
  xs.reserve(points.size());
  ys.reserve(points.size());
  for (const auto& p : points) {
    xs.push_back(p.x);
    ys.push_back(p.y);
  }
  const Axis ax = detect_axis(std::move(xs), "x", source), ay = detect_axis(std::move(ys), "y", source);
  if (ax.count * ay.count != points.size())
    throw HeightMapFileError(source + ": inconsistent XYZ grid: " + std::to_string(points.size()) +
                             " points do not fill the " + std::to_string(ax.count) + " × " + std::to_string(ay.count) +
                             " grid spanned by the distinct x and y values (needs " +
                             std::to_string(ax.count * ay.count) + ")");
  std::vector<double> z(points.size(), 0.0);
  std::vector<std::size_t> seen(points.size(), 0); // line that filled each node, 0 = empty
  for (const auto& p : points) {
    const std::size_t k = grid_index(p.y, ay) * ax.count + grid_index(p.x, ax);
    if (seen[k])
      fail(source, p.line,
           "duplicate grid point (x, y) = (" + format_number(p.x) + ", " + format_number(p.y) +
               ") m, first given on line " + std::to_string(seen[k]));
    seen[k] = p.line;
    z[k] = p.z;
  }
  HeightMap map = checked_map(ax.count, ay.count, ax.spacing, ay.spacing, std::move(z), source);
  for (const auto& [k, v] : h.metadata) map.set_metadata(k, v);
  if (ax.origin != 0.0) map.set_metadata("x_offset", ax.origin);
  if (ay.origin != 0.0) map.set_metadata("y_offset", ay.origin);
  return map;
}

} // namespace

HeightMap read_xyz(std::istream& in, const std::string& source) {
  return as_file_error(source, [&] { return read_columns(in, source); });
}

void write_xyz(const HeightMap& map, std::ostream& out) {
  out << "# static-friction height map (XYZ columns: x y z)\n# xy_units = m\n# z_units = m\n";
  for (const auto& [k, v] : map.metadata())
    if (k != "x_offset" && k != "y_offset") out << "# meta." << k << " = " << v << "\n";
  const double x0 = map.metadata_number("x_offset").value_or(0.0), y0 = map.metadata_number("y_offset").value_or(0.0);
  for (std::size_t j = 0; j < map.ny(); ++j)
    for (std::size_t i = 0; i < map.nx(); ++i)
      out << format_number(x0 + static_cast<double>(i) * map.dx()) << " "
          << format_number(y0 + static_cast<double>(j) * map.dy()) << " " << format_number(map(i, j)) << "\n";
}

} // namespace friction_law::model
