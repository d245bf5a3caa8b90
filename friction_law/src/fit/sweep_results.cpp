#include "friction_law/fit/sweep_results.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/runtime/atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace friction_law::fit {

const char* const sweep_csv_header =
    "index,point,sample,seed,p_n_Pa,R_a_m,E_Pa,F_s_N,delta_l_m,mu_s,tau_s_Pa,A_r_m2,area_fraction,"
    "F_s_valid,delta_l_valid,seconds";

std::string format_row(const SweepRow& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%zu,%zu,%d,%llu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%.6g",
                r.index, r.point, r.sample, static_cast<unsigned long long>(r.seed), r.pressure, r.roughness, r.modulus,
                r.friction_force, r.limiting_displacement, r.coefficient, r.shear_strength, r.real_area,
                r.area_fraction, r.friction_force_valid ? 1 : 0, r.limiting_displacement_valid ? 1 : 0, r.seconds);
  return buf;
}

namespace {

bool parse_row(const std::string& line, SweepRow& r) {
  unsigned long long seed = 0;
  int used = 0, fs_valid = -1, dl_valid = -1;
  const int n = std::sscanf(line.c_str(), "%zu,%zu,%d,%llu,%lg,%lg,%lg,%lg,%lg,%lg,%lg,%lg,%lg,%d,%d,%lg%n", &r.index,
                            &r.point, &r.sample, &seed, &r.pressure, &r.roughness, &r.modulus, &r.friction_force,
                            &r.limiting_displacement, &r.coefficient, &r.shear_strength, &r.real_area, &r.area_fraction,
                            &fs_valid, &dl_valid, &r.seconds, &used);
  r.seed = seed;
  r.friction_force_valid = fs_valid == 1;
  r.limiting_displacement_valid = dl_valid == 1;
  const bool flag = (fs_valid == 0 || fs_valid == 1) && (dl_valid == 0 || dl_valid == 1);
  return n == 16 && flag && static_cast<std::size_t>(used) == line.size();
}

// Complete rows and whether the last line was torn.
std::vector<SweepRow> read_rows(const std::string& path, bool& torn_tail) {
  torn_tail = false;
  std::vector<SweepRow> rows;
  std::ifstream in(path, std::ios::binary);
  if (!in) return rows;
  std::ostringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  std::size_t start = 0;
  int line_no = 0;
  while (start < all.size()) {
    const std::size_t end = all.find('\n', start);
    const bool last = end == std::string::npos;
    const std::string line = all.substr(start, last ? std::string::npos : end - start);
    ++line_no;
    start = last ? all.size() : end + 1;
    if (line_no == 1 && line == sweep_csv_header) continue;
    SweepRow r{};
    if (!last && parse_row(line, r)) {
      rows.push_back(r);
      continue;
    }
    if (last) { // no newline yet: the writer died in the middle of this row
      torn_tail = true;
      break;
    }
    throw InputError("sweep results '" + path + "' line " + std::to_string(line_no), NAN,
                     "a row of the 16 comma-separated columns of the header (a file written before the "
                     "validity columns must be run again)");
  }
  return rows;
}

} // namespace

std::vector<SweepRow> read_sweep_results(const std::string& path) {
  bool torn = false;
  return read_rows(path, torn);
}

namespace {

// Writes `rows` under the header through a temporary file and a rename; on any failure `path`
// is left as it was.
void replace_results(const std::string& path, const std::vector<SweepRow>& rows) {
  std::string text = std::string(sweep_csv_header) + "\n";
  for (const auto& r : rows) text += format_row(r) + "\n";
  try {
    runtime::write_file_atomically(path, text);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("sweep results: ") + e.what() + " (disk full or no permission?)", NAN,
                     "a writable path");
  }
}

} // namespace

SweepResultsWriter::SweepResultsWriter(const std::string& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec) || std::filesystem::file_size(path_, ec) == 0) replace_results(path_, {});
}

void SweepResultsWriter::append(const SweepRow& row) {
  std::error_code ec;
  const auto size_before = std::filesystem::file_size(path_, ec);
  std::ofstream out(path_, std::ios::app);
  out << format_row(row) << "\n";
  out.flush();
  if (out) return;
  out.close();
  // A disk that fills mid-row leaves part of a line: cut it off, so the file holds whole rows only.
  if (!ec) std::filesystem::resize_file(path_, size_before, ec);
  throw InputError("sweep results '" + path_ + "' (write failed: disk full?)", NAN, "a writable path");
}

void repair_sweep_results(const std::string& path) {
  bool torn = false;
  const auto rows = read_rows(path, torn);
  if (torn) replace_results(path, rows);
}

} // namespace friction_law::fit
