#pragma once
// A measured or generated rough surface (thesis §3.4): heights z [m] on a regular nx × ny grid
// with spacings dx, dy [m]. Storage is row-major with x fastest: z(i, j) = heights()[j·nx + i],
// i = 0..nx−1 along x, j = 0..ny−1 along y; point (i, j) sits at (x, y) = (i·dx, j·dy).
//
// Metadata is a small key → text table (generator parameters, the correlation length to spacing
// ratio β/Δx, provenance). Numbers are stored as the shortest text that reads back to the same
// double, so they survive every file format unchanged.
#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace friction_law::model {

class HeightMap {
public:
  // A flat map (all heights zero). nx, ny >= 1; dx, dy finite and > 0. Throws InputError.
  HeightMap(std::size_t nx, std::size_t ny, double dx, double dy);
  // Takes the heights (nx·ny finite values, row-major as above). Throws InputError.
  HeightMap(std::size_t nx, std::size_t ny, double dx, double dy, std::vector<double> heights);

  std::size_t nx() const noexcept { return nx_; }
  std::size_t ny() const noexcept { return ny_; }
  std::size_t size() const noexcept { return z_.size(); }
  double dx() const noexcept { return dx_; }
  double dy() const noexcept { return dy_; }
  double length_x() const noexcept { return static_cast<double>(nx_) * dx_; } // nx·dx [m]
  double length_y() const noexcept { return static_cast<double>(ny_) * dy_; } // ny·dy [m]

  double operator()(std::size_t i, std::size_t j) const noexcept { return z_[j * nx_ + i]; }
  double& operator()(std::size_t i, std::size_t j) noexcept { return z_[j * nx_ + i]; }
  std::span<const double> heights() const noexcept { return z_; }
  std::span<double> heights() noexcept { return z_; }

  // Metadata. Keys are identifiers ([A-Za-z0-9_.-]+); values are one line of text.
  const std::map<std::string, std::string>& metadata() const noexcept { return metadata_; }
  void set_metadata(const std::string& key, const std::string& value);
  void set_metadata(const std::string& key, double value);
  // The value of key read as a number, or nullopt when absent or not a number.
  std::optional<double> metadata_number(const std::string& key) const;

private:
  std::size_t nx_, ny_;
  double dx_, dy_;
  std::vector<double> z_;
  std::map<std::string, std::string> metadata_;
};

// True when key can name a metadata entry ([A-Za-z0-9_.-]+).
bool valid_metadata_key(const std::string& key);

// Arithmetic mean of the heights [m].
double mean_height(const HeightMap& map);

} // namespace friction_law::model
