#pragma once
// The raw results of a sweep: one CSV row per finished task (grid point × surface), appended and
// flushed as soon as the task ends, so a killed sweep loses nothing it finished. Reading tolerates
// a torn last line (the process died while writing it): that task simply runs again.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace friction_law::fit {

struct SweepRow {
  std::size_t index; // task index
  std::size_t point;
  int sample;
  std::uint64_t seed;
  double pressure;              // p_n [Pa]
  double roughness;             // R_a [m], requested
  double modulus;               // E [Pa]
  double friction_force;        // F_s [N]
  double limiting_displacement; // δ_l [m]
  double coefficient;           // μ_s = F_s / (p_n A_n)
  double shear_strength;        // τ_s = F_s / A_n [Pa]
  double real_area;             // A_r [m²]
  double area_fraction;         // A_r / A_n
  double seconds;               // wall time of the task
  // Whether the contact model's assumptions hold for F_s (and μ_s, τ_s) and for δ_l
  // (model/contact_validity.hpp); fit leaves invalid rows out only when told.
  bool friction_force_valid = true;
  bool limiting_displacement_valid = true;
};

extern const char* const sweep_csv_header;

std::string format_row(const SweepRow& row);

// Rows of the file (missing file: none). Throws InputError naming file and line for a malformed
// line other than a torn last one.
std::vector<SweepRow> read_sweep_results(const std::string& path);

// Appends rows one at a time, each flushed at once; creates the file with its header.
class SweepResultsWriter {
public:
  explicit SweepResultsWriter(const std::string& path);
  void append(const SweepRow& row); // not thread-safe: the caller serialises

private:
  std::string path_;
};

// Rewrites the file with only its complete rows (temp file + rename), dropping a torn last line.
void repair_sweep_results(const std::string& path);

} // namespace friction_law::fit
