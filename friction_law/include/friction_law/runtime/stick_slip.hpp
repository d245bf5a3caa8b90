#pragma once
// Stick/slip update of one contact point over one increment: an elastic tangential spring of
// stiffness k_t = tau_s(p)/delta_l(p) (pre-sliding with the limiting displacement delta_l), a
// trial traction, and a radial return onto |tau| <= tau_lim. Theory, tangents and conventions:
// docs/theory/stick-slip.md.
//
// Conventions: SI units; p > 0 in compression; one (NFDIR = 1, 2D models) or two (NFDIR = 2, 3D
// models) slip directions, the same local axes for slip, elastic slip and traction.
//
// The update is a pure function of its arguments: the state it reads is the start-of-increment
// state, the state it returns is the end-of-increment state. Replaying an increment after a
// cut-back with the same start state gives the same answer bit for bit. No allocation, no global
// state, noexcept; errors come back as an UpdateStatus and leave every output untouched.
#include <array>
#include <cstdint>
#include <span>

namespace friction_law::runtime {

// The law's values at the current pressure p, as the runtime evaluator produces them.
struct LawPoint {
  double tau_s;     // static friction stress [Pa], >= 0
  double dtau_dp;   // d tau_s/d p [-]
  double delta_l;   // limiting (pre-sliding) displacement [m], >= 0 (0: the law defines none)
  double ddelta_dp; // d delta_l/d p [m/Pa]
};

enum class UpdateStatus : std::uint8_t {
  ok,
  invalid_input,   // NaN/inf, negative tau_s, delta_l, accumulated slip or dissipation, bad NFDIR or settings
  numerical_error, // finite inputs gave a non-finite result (overflow, e.g. tau_s/delta_min > DBL_MAX)
  size_mismatch,   // batch call: the spans have different lengths
};

enum class Branch : std::uint8_t { stick, slip, open };

const char* update_status_name(UpdateStatus s) noexcept;
const char* branch_name(Branch b) noexcept;

// Per-contact-point history. Components beyond NFDIR are ignored on input and zero on output.
struct SlipState {
  std::array<double, 2> elastic_slip{}; // gamma_e: stretch of the tangential spring [m]
  double accumulated_slip = 0.0;        // sum of |plastic slip increments| [m], >= 0
  double dissipation = 0.0;             // frictional work per unit area [J/m^2], >= 0
  bool sliding = false;                 // the last increment ended on the slip branch
};

// What the solver gives for one point and one increment.
struct StickSlipInput {
  LawPoint law{};                         // at `pressure`; not read when the contact is open
  double pressure = 0.0;                  // p [Pa], > 0 in compression; p <= 0 means open
  std::array<double, 2> slip_increment{}; // Delta gamma [m] in the slip directions
  bool open = false;                      // the solver reports the contact open
};

struct StickSlipResult {
  std::array<double, 2> traction{};     // tau [Pa], same sign as gamma_e (tau = k_t gamma_e on stick)
  std::array<double, 4> dtau_dgamma{};  // d tau_i/d Delta gamma_j at [i*2 + j] [Pa/m]; only i, j < NFDIR are set
  std::array<double, 2> dtau_dp{};      // d tau_i/d p [-]
  std::array<double, 2> plastic_slip{}; // Delta gamma_slip, the part of Delta gamma not stored in the spring [m]
  double dissipation_increment = 0.0;   // tau . Delta gamma_slip [J/m^2], >= 0
  double traction_limit = 0.0;          // |tau| bound: tau_s, times dynamic_ratio while sliding [Pa]; 0 when open
  SlipState state{};                    // end-of-increment state: store it only when the increment is accepted
  Branch branch = Branch::open;
};

struct StickSlipSettings {
  // Dynamic coefficient after gross sliding as the ratio mu_d/mu_s in (0, 1]: while the state says
  // `sliding`, tau_lim = ratio * tau_s(p) (and the slip threshold ratio * delta_l). 1 disables it.
  double dynamic_ratio = 1.0;
  // Floor on delta_l [m] > 0. Below it the contact is treated as rigid-plastic with the finite
  // stiffness tau_s/delta_min, so k_t never divides by zero (p -> 0, Coulomb laws with delta_l = 0).
  double delta_min = 1e-9;
};

// NFDIR = slip_directions (1 or 2). On any status but ok, `out` is not written.
UpdateStatus update_stick_slip(int slip_directions, const StickSlipInput& in, const SlipState& start,
                               StickSlipResult& out, const StickSlipSettings& settings = {}) noexcept;

// The same update over arrays of points, element by element, bit-identical to the scalar call.
// status[i] is the status of point i (out[i] untouched unless ok). Returns ok if every point was ok,
// else the first non-ok status; size_mismatch (nothing written) if the spans differ in length.
UpdateStatus update_stick_slip(int slip_directions, std::span<const StickSlipInput> in,
                               std::span<const SlipState> start, std::span<StickSlipResult> out,
                               std::span<UpdateStatus> status, const StickSlipSettings& settings = {}) noexcept;

} // namespace friction_law::runtime
