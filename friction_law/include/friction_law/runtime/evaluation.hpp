#pragma once
// The result of one law evaluation, and the counters a caller keeps to see how often its points
// left the validity box. SI units throughout: Pa, m, 1/Pa, m/Pa.
#include <cstdint>

namespace friction_law::runtime {

enum class Status : std::uint8_t {
  ok,              // inside the validity box
  clamped,         // outside; evaluated at the nearest box point (policy clamp)
  extrapolated,    // outside; the law's formula continued (policy extrapolate)
  out_of_range,    // outside and the policy is error: outputs are zero
  invalid_input,   // p_n < 0, R_a <= 0, E <= 0, or a NaN/inf input: outputs are zero
  numerical_error, // a finite input gave a non-finite output (overflow far outside the box)
};

// True for the statuses whose outputs are meaningful.
constexpr bool has_values(Status s) noexcept {
  return s == Status::ok || s == Status::clamped || s == Status::extrapolated;
}

const char* status_name(Status s) noexcept;

struct Evaluation {
  double mu_s = 0.0;      // static friction coefficient tau_s/p_n [-]
  double tau_s = 0.0;     // static friction stress F_s/A_n [Pa]
  double delta_l = 0.0;   // limiting (pre-sliding) displacement [m]; 0 if the law defines none
  double dmu_dp = 0.0;    // d mu_s/d p_n [1/Pa]
  double dtau_dp = 0.0;   // d tau_s/d p_n [-]
  double ddelta_dp = 0.0; // d delta_l/d p_n [m/Pa]
  bool in_range = false;  // the input point lies inside the validity box
  Status status = Status::invalid_input;
};

// Caller-owned counters: the Law itself stays immutable (thread-safe without atomics, no
// contended cache line between threads). Keep one per thread and add them up with +=.
struct EvaluationCounters {
  std::uint64_t evaluations = 0;
  std::uint64_t clamped = 0;
  std::uint64_t extrapolated = 0;
  std::uint64_t errors = 0; // out_of_range + invalid_input + numerical_error

  void record(Status s) noexcept {
    ++evaluations;
    clamped += s == Status::clamped;
    extrapolated += s == Status::extrapolated;
    errors += !has_values(s);
  }
  EvaluationCounters& operator+=(const EvaluationCounters& o) noexcept {
    evaluations += o.evaluations;
    clamped += o.clamped;
    extrapolated += o.extrapolated;
    errors += o.errors;
    return *this;
  }
};

} // namespace friction_law::runtime
