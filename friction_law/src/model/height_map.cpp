#include "friction_law/model/height_map.hpp"

#include "friction_law/model/input_error.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace friction_law::model {
namespace {

void check_grid(std::size_t nx, std::size_t ny, double dx, double dy) {
  if (nx < 1) throw InputError("nx", static_cast<double>(nx), "integer >= 1");
  if (ny < 1) throw InputError("ny", static_cast<double>(ny), "integer >= 1");
  require_positive("dx", dx);
  require_positive("dy", dy);
}

} // namespace

bool valid_metadata_key(const std::string& key) {
  if (key.empty()) return false;
  for (char c : key) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

HeightMap::HeightMap(std::size_t nx, std::size_t ny, double dx, double dy) : nx_(nx), ny_(ny), dx_(dx), dy_(dy) {
  check_grid(nx, ny, dx, dy);
  z_.assign(nx * ny, 0.0);
}

HeightMap::HeightMap(std::size_t nx, std::size_t ny, double dx, double dy, std::vector<double> heights)
    : nx_(nx), ny_(ny), dx_(dx), dy_(dy), z_(std::move(heights)) {
  check_grid(nx, ny, dx, dy);
  if (z_.size() != nx * ny)
    throw InputError("heights.size()", static_cast<double>(z_.size()), "nx*ny = " + std::to_string(nx * ny));
  for (std::size_t k = 0; k < z_.size(); ++k)
    if (!std::isfinite(z_[k])) throw InputError("height[" + std::to_string(k) + "]", z_[k], "finite");
}

void HeightMap::set_metadata(const std::string& key, const std::string& value) {
  if (!valid_metadata_key(key)) throw std::invalid_argument("metadata key '" + key + "' must match [A-Za-z0-9_.-]+");
  if (value.find_first_of("\n\r") != std::string::npos || value.find('\0') != std::string::npos)
    throw std::invalid_argument("metadata value for '" + key + "' must be one line of text");
  metadata_[key] = value;
}

void HeightMap::set_metadata(const std::string& key, double value) {
  // Shortest text that reads back to the same double.
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  set_metadata(key, std::string(buf, result.ptr));
}

std::optional<double> HeightMap::metadata_number(const std::string& key) const {
  const auto it = metadata_.find(key);
  if (it == metadata_.end()) return std::nullopt;
  const char* begin = it->second.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

double mean_height(const HeightMap& map) {
  const auto z = map.heights();
  return std::accumulate(z.begin(), z.end(), 0.0) / static_cast<double>(z.size());
}

} // namespace friction_law::model
