#pragma once
// A measured stress relaxation curve ψ(t) = σ(t)/ε0 (thesis eq. 3.7, Fig. 3.8) and its CSV reader.
//
// CSV format (read_relaxation_csv):
//   * two comma-separated columns, time then modulus; spaces around fields are ignored;
//   * blank lines and everything after '#' on a line are ignored;
//   * an optional header line (the first non-comment line, recognised because its first field is
//     not a number) may declare units as a suffix "_unit" or in brackets "[unit]" / "(unit)":
//       time:    s (default), ms, min, h
//       modulus: Pa (default), kPa, MPa, GPa, N/m^2, N/mm^2
//     e.g. "time_s,psi_MPa" or "t [s], psi [MPa]". Values are converted to SI (s, Pa) on reading,
//     so nothing past this reader sees any other unit;
//   * times must be finite, >= 0 and strictly increasing; moduli finite and > 0.
// Every problem is reported as a DataFileError naming the file and the 1-based line.
#include <cstddef>
#include <filesystem>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace friction_law::model {

struct RelaxationCurve {
  std::vector<double> time;    // t [s], strictly increasing, >= 0
  std::vector<double> modulus; // ψ(t) [Pa], > 0
  std::size_t size() const noexcept { return time.size(); }
};

// A malformed data file: the message reads "FILE:LINE: what is wrong (what was expected)".
class DataFileError : public std::invalid_argument {
public:
  DataFileError(std::string file, std::size_t line, const std::string& problem);
  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; } // 0 when the problem is not on one line

private:
  std::string file_;
  std::size_t line_;
};

// Reads the CSV described above; `source_name` is used in error messages only.
RelaxationCurve read_relaxation_csv(std::istream& in, const std::string& source_name);
RelaxationCurve read_relaxation_csv(const std::filesystem::path& file);

// Checks the invariants above (sizes equal, t >= 0 strictly increasing, ψ > 0, all finite);
// throws InputError naming the offending sample. Used by the fit for curves built in code.
void validate_relaxation_curve(const RelaxationCurve& curve);

} // namespace friction_law::model
