#pragma once
// The stick/slip update (stick_slip.hpp) for a block of points in structure-of-arrays form: one
// branch-free loop over the points that GCC vectorises (stick_slip_block.cpp), for solvers and the
// C API's array call, which hold many points of one contact pair.
//
// Contract: every point whose `scalar` flag comes back 0 got exactly update_stick_slip's result,
// bit for bit, with status ok. A point whose flag is 1 (invalid input, a non-finite result, or a
// spring stretch or traction so small or large that |u| needs std::hypot) is not computed here:
// the caller runs update_stick_slip on it, which gives its status and result. Valid inputs of
// everyday size never set the flag.
#include "friction_law/runtime/stick_slip.hpp"

#include <array>
#include <cstddef>

namespace friction_law::runtime {

inline constexpr std::size_t stick_slip_block_size = 128;

// The inputs of up to stick_slip_block_size points; flags as 0.0/1.0 so that every lane is a double.
// Components of index >= NFDIR must be 0.
struct StickSlipBlockInput {
  template <class T> using Lanes = std::array<T, stick_slip_block_size>;
  Lanes<double> tau_s, dtau_dp, delta_l, ddelta_dp; // the law at `pressure` (StickSlipInput::law)
  Lanes<double> pressure, open;
  Lanes<double> increment0, increment1;
  Lanes<double> elastic0, elastic1, accumulated, dissipation, sliding; // start-of-increment state
};

// The results, field by field as in StickSlipResult; `branch` holds the Branch value.
struct StickSlipBlockOutput {
  template <class T> using Lanes = std::array<T, stick_slip_block_size>;
  Lanes<double> traction0, traction1;
  Lanes<double> dtau_dgamma0, dtau_dgamma1, dtau_dgamma2, dtau_dgamma3;
  Lanes<double> dtau_dp0, dtau_dp1, plastic0, plastic1;
  Lanes<double> dissipation_increment, traction_limit;
  Lanes<double> elastic0, elastic1, accumulated, dissipation, sliding;
  Lanes<double> branch;
  Lanes<double> scalar; // 1: not computed here, run update_stick_slip on this point
};

// Points [0, n) of `in` (n <= stick_slip_block_size) with NFDIR = slip_directions (1 or 2) and
// valid settings (the caller checks them, as update_stick_slip would).
void update_stick_slip_block(int slip_directions, std::size_t n, const StickSlipSettings& settings,
                             const StickSlipBlockInput& in, StickSlipBlockOutput& out) noexcept;

} // namespace friction_law::runtime
