// WLF shift, thesis eq. 3.2–3.5 and Table 3.1.
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/wlf.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace friction_law::model;
using friction_law::InputError;
using friction_law::NumericalError;

namespace {
constexpr double k = celsius_to_kelvin_offset;
const WlfPreset& pu95 = pu95_shore_a;
} // namespace

TEST(Wlf, PresetsAreTable31InKelvin) {
  EXPECT_NEAR(pu95.glass_transition_temperature, 227.65, 1e-12);
  EXPECT_NEAR(pu95.reference_temperature, 277.65, 1e-12);
  EXPECT_NEAR(wlf_preset("pu80").glass_transition_temperature, -65.4 + k, 1e-12);
  EXPECT_NEAR(wlf_preset("pu90").reference_temperature, 4.7 + k, 1e-12);
  for (const auto& p : wlf_presets) // the thesis defines Tr = Tg + 50 °C
    EXPECT_NEAR(p.reference_temperature - p.glass_transition_temperature, 50.0, 1e-9) << p.name;
  EXPECT_THROW(wlf_preset("pu70"), InputError);
}

TEST(Wlf, ShiftIsOneAtTheReferenceTemperature) {
  for (const auto& p : wlf_presets) EXPECT_EQ(wlf_log10_shift(p.reference_temperature, p.reference_temperature), 0.0);
  const WlfShift s = wlf_shift(300.0, 300.0, pu95.reference_temperature, pu95.glass_transition_temperature);
  EXPECT_DOUBLE_EQ(s.shift_factor, 1.0);
  EXPECT_EQ(s.q, 0.0);
}

// Warmer rubber relaxes faster: a_T < 1 above Tr, > 1 below, decreasing all the way, towards −C1.
TEST(Wlf, SignAndMonotonicity) {
  const double tr = pu95.reference_temperature;
  EXPECT_LT(wlf_log10_shift(tr + 10.0, tr), 0.0);
  EXPECT_GT(wlf_log10_shift(tr - 10.0, tr), 0.0);
  double previous = wlf_log10_shift(tr - 100.0, tr);
  for (double t = tr - 99.0; t <= tr + 300.0; t += 1.0) {
    const double v = wlf_log10_shift(t, tr);
    EXPECT_LT(v, previous) << "T = " << t;
    previous = v;
  }
  EXPECT_NEAR(wlf_log10_shift(tr + 1e7, tr), -8.86, 1e-3);
}

// PU 95, measured at room temperature T0 = 20 °C (the thesis's example), shifted to Tr = 4.5 °C and to
// Tf = Tg + 100 °C = 54.5 °C. By hand: log10 a_T0 = −8.86·15.5/117 = −1.173761,
// log10 a_Tf = −8.86·50/151.5 = −2.924092, so Q(Tr) = +1.173761 and Q(Tf) = −1.750331.
TEST(Wlf, Eq35ExampleForPu95) {
  const double t0 = 20.0 + k, tg = pu95.glass_transition_temperature, tr = pu95.reference_temperature;
  const WlfShift to_tr = wlf_shift(tr, t0, tr, tg);
  EXPECT_NEAR(to_tr.log10_aT0, -1.173761, 1e-6);
  EXPECT_NEAR(to_tr.q, 1.173761, 1e-6);
  EXPECT_NEAR(to_tr.shift_factor, std::pow(10.0, 1.173761), 1e-4);
  const WlfShift to_tf = wlf_shift(54.5 + k, t0, tr, tg);
  EXPECT_NEAR(to_tf.log10_aT, -2.924092, 1e-6);
  EXPECT_NEAR(to_tf.q, -1.750331, 1e-6);
  EXPECT_LT(to_tf.shift_factor, 1.0); // hotter than the test: shorter times
}

TEST(Wlf, ValidityRangeIsOpenTgToTgPlus100) {
  const double tg = pu95.glass_transition_temperature, tr = pu95.reference_temperature;
  EXPECT_FALSE(wlf_in_validity_range(tg, tg));
  EXPECT_TRUE(wlf_in_validity_range(tg + 0.5, tg));
  EXPECT_TRUE(wlf_in_validity_range(20.0 + k, tg));
  EXPECT_FALSE(wlf_in_validity_range(tg + 100.0, tg));
  const WlfShift s = wlf_shift(90.0 + k, 20.0 + k, tr, tg); // 90 °C > Tg + 100 = 54.5 °C: flagged, not refused
  EXPECT_FALSE(s.temperature_in_range);
  EXPECT_TRUE(s.measurement_temperature_in_range);
  EXPECT_TRUE(std::isfinite(s.q));
}

TEST(Wlf, RefusesThePoleAndBeyondAndBadInput) {
  const double tr = pu95.reference_temperature, tg = pu95.glass_transition_temperature;
  EXPECT_THROW(wlf_log10_shift(tr - 101.5, tr), InputError);                  // denominator C2 + T − Tr = 0
  EXPECT_THROW(wlf_log10_shift(tr - 150.0, tr), InputError);                  // beyond the pole the sign flips
  EXPECT_THROW(wlf_shift(tr - 101.5 + 1e-9, 293.15, tr, tg), NumericalError); // 10^Q overflows
  EXPECT_THROW(wlf_log10_shift(0.0, tr), InputError);
  EXPECT_THROW(wlf_log10_shift(std::nan(""), tr), InputError);
  EXPECT_THROW(wlf_log10_shift(300.0, tr, WlfConstants{8.86, -1.0}), InputError);
  EXPECT_THROW(wlf_shift(300.0, 293.15, tr, -5.0), InputError);
}

// φ_T(t) = φ_T0(t / shift) and ψ_T(t) = ψ_T0(t / shift): time–temperature superposition.
TEST(Wlf, ShiftedMaterialIsTheSameCurveOnAScaledTimeAxis) {
  const auto measured = ViscoelasticMaterial::standard_linear_solid(6.43e7, 2.34e8, 1.49e9); // Table 4.2, at T0
  const WlfShift s = wlf_shift(40.0 + k, 20.0 + k, pu95.reference_temperature, pu95.glass_transition_temperature);
  ASSERT_LT(s.shift_factor, 1.0);
  const auto hot = shift_to_temperature(measured, s);
  for (double t : {0.0, 0.3, 1.0, 5.0, 30.0}) {
    EXPECT_NEAR(hot.creep_compliance(t), measured.creep_compliance(t / s.shift_factor),
                1e-12 * measured.creep_compliance(t));
    EXPECT_NEAR(hot.relaxation_modulus(t), measured.relaxation_modulus(t / s.shift_factor), 1e-6 * 6.43e7);
    if (t > 0.0) {
      EXPECT_LT(hot.relaxation_modulus(t), measured.relaxation_modulus(t)); // hotter relaxes faster
    }
  }
  EXPECT_DOUBLE_EQ(hot.instantaneous_compliance(), measured.instantaneous_compliance());
}
