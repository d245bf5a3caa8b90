#pragma once
// What the runtime does with a point outside a law's validity box (docs/performance.md, "speed against
// accuracy"): every tier states its box, and the user's policy applies outside it.
#include <optional>
#include <string_view>

namespace friction_law::runtime {

enum class OutOfRangePolicy {
  clamp,       // evaluate mu_s and delta_l at the nearest point of the box; tau_s = mu_s * p_n
  extrapolate, // evaluate the law's own formula outside the box (p_n floored, see law.hpp)
  error,       // return Status::out_of_range with zero outputs
};

// "clamp", "extrapolate", "error" (the spelling used in law files and on the command line).
std::string_view policy_name(OutOfRangePolicy policy) noexcept;
std::optional<OutOfRangePolicy> parse_policy(std::string_view name) noexcept;

} // namespace friction_law::runtime
