// The height-map readers (.gsf, .xyz, ASCII matrix) on arbitrary bytes; the first byte picks the
// reader. A file is either read into a map whose grid and heights are finite, or refused with
// HeightMapFileError: any other exception escaping a reader is a finding (docs/reliability.md).
#include "fuzz_invariants.hpp"

#include "friction_law/model/height_map_io.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using namespace friction_law::model;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1), std::ios::binary);
  try {
    const HeightMap map = data[0] % 3 == 0   ? read_gsf(in, "fuzz.gsf")
                          : data[0] % 3 == 1 ? read_xyz(in, "fuzz.xyz")
                                             : read_ascii_matrix(in, "fuzz.txt");
    fuzz::require(map.nx() >= 1 && map.ny() >= 1 && map.size() == map.nx() * map.ny(), "a map has nx * ny heights");
    fuzz::require(fuzz::all_finite({map.dx(), map.dy(), map.length_x(), map.length_y()}) && map.dx() > 0.0 &&
                      map.dy() > 0.0,
                  "spacings are finite and > 0, extents finite");
    for (double z : map.heights()) fuzz::require(std::isfinite(z), "heights are finite");
  } catch (const HeightMapFileError&) {
    // the documented failure
  }
  return 0;
}
