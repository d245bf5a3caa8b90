#pragma once
// Numbers for the fuzz targets: raw bit patterns (NaN, inf, subnormals, negative zero) mixed with
// values spread over many decades around a typical magnitude, so that both the guards and the
// physics behind them are reached.
#include <fuzzer/FuzzedDataProvider.h>

#include <bit>
#include <cmath>
#include <cstdint>

namespace fuzz {

inline double any_double(FuzzedDataProvider& in, double typical) {
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
  case 0: return std::bit_cast<double>(in.ConsumeIntegral<std::uint64_t>());
  case 1: return in.ConsumeFloatingPoint<double>();
  case 2: return typical * std::pow(10.0, in.ConsumeFloatingPointInRange<double>(-12.0, 12.0));
  default: {
    static constexpr double special[] = {0.0,
                                         -0.0,
                                         1.0,
                                         -1.0,
                                         5e-324,
                                         2.2250738585072014e-308,
                                         1.7976931348623157e308,
                                         -1.7976931348623157e308,
                                         INFINITY,
                                         -INFINITY,
                                         NAN};
    return special[in.ConsumeIntegralInRange<std::size_t>(0, std::size(special) - 1)];
  }
  }
}

// Mostly a physical value (typical times 10^[-3, 3], either sign rarely), sometimes anything.
inline double physical(FuzzedDataProvider& in, double typical) {
  if (in.ConsumeIntegralInRange<int>(0, 7) == 0) return any_double(in, typical);
  return typical * std::pow(10.0, in.ConsumeFloatingPointInRange<double>(-3.0, 3.0));
}

} // namespace fuzz
