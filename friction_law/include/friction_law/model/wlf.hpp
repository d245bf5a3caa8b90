#pragma once
// Williams–Landel–Ferry time–temperature shift (thesis §3.2.1, eq. 3.2–3.5, Table 3.1).
//
//   log10 a_T = −C1 (T − Tr) / (C2 + T − Tr)          (eq. 3.2; C1 = 8.86, C2 = 101.5 K)
//   Q = log10 a_T − log10 a_T0                          (eq. 3.4–3.5)
//
// Sign convention: every relaxation/retardation time at temperature T is a_T times its value at Tr
// (eq. 3.3: G'(ω, T) = G'(a_T ω, Tr)). Above Tr, a_T < 1: the rubber relaxes faster. A material
// measured at T0 and used at T therefore has its times multiplied by a_T/a_T0 = 10^Q.
//
// All temperatures are absolute, in kelvin; C2 is a temperature difference (same in K and °C).
// The law is an empirical fit valid for Tg < T < Tg + 100 K; outside it results are flagged, not
// refused. It is refused where it has no meaning: at and beyond its pole T = Tr − C2.
#include "friction_law/model/viscoelastic.hpp"

#include <array>
#include <string_view>

namespace friction_law::model {

inline constexpr double celsius_to_kelvin_offset = 273.15; // T[K] = T[°C] + 273.15

struct WlfConstants {
  double c1 = 8.86;  // [-]
  double c2 = 101.5; // [K]
};

// Table 3.1 (converted from °C to K): glass transition Tg and WLF reference Tr = Tg + 50 K.
struct WlfPreset {
  std::string_view name;
  double glass_transition_temperature; // Tg [K]
  double reference_temperature;        // Tr [K]
};
inline constexpr WlfPreset pu80_shore_a{"pu80", -65.4 + celsius_to_kelvin_offset, -15.4 + celsius_to_kelvin_offset};
inline constexpr WlfPreset pu90_shore_a{"pu90", -45.3 + celsius_to_kelvin_offset, 4.7 + celsius_to_kelvin_offset};
inline constexpr WlfPreset pu95_shore_a{"pu95", -45.5 + celsius_to_kelvin_offset, 4.5 + celsius_to_kelvin_offset};
inline constexpr std::array wlf_presets{pu80_shore_a, pu90_shore_a, pu95_shore_a};
// Throws InputError (listing the known names) for an unknown name.
const WlfPreset& wlf_preset(std::string_view name);

// eq. 3.2. Throws InputError for T <= 0 K, Tr <= 0 K, C1 or C2 <= 0, or T <= Tr − C2 (pole).
double wlf_log10_shift(double temperature, double reference_temperature, const WlfConstants& c = {});

// Tg < T < Tg + 100 K, the range the thesis gives for the WLF law.
bool wlf_in_validity_range(double temperature, double glass_transition_temperature);

struct WlfShift {
  double log10_aT = 0.0;                        // eq. 3.2 at T
  double log10_aT0 = 0.0;                       // eq. 3.4 at T0
  double q = 0.0;                               // eq. 3.5, decades
  double shift_factor = 1.0;                    // a_T / a_T0 = 10^Q: times at T = shift_factor × times at T0
  bool temperature_in_range = true;             // T within Tg < T < Tg + 100 K
  bool measurement_temperature_in_range = true; // T0 within the same range
};

// Shift from a measurement temperature T0 to a use temperature T (eq. 3.2–3.5).
// Throws NumericalError if 10^Q overflows or underflows (only possible very close to the pole).
WlfShift wlf_shift(double temperature, double measurement_temperature, double reference_temperature,
                   double glass_transition_temperature, const WlfConstants& c = {});

// The material measured at T0, as it behaves at T: retardation times × a_T/a_T0, so that
// φ_T(t) = φ_T0(t / shift_factor) and likewise for ψ.
ViscoelasticMaterial shift_to_temperature(const ViscoelasticMaterial& measured, const WlfShift& shift);

} // namespace friction_law::model
