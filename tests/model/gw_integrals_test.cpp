#include "friction_law/model/gw_integrals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using friction_law::model::gw_integral;

TEST(GwIntegrals, TabulatedValuesOfThreeHalves) {
  // Tabulated: F_3/2(0) = 0.43002, F_3/2(1) = 0.075668, F_3/2(2) = 0.0066482.
  EXPECT_NEAR(gw_integral(1.5, 0.0), 0.43002, 5e-6);
  EXPECT_NEAR(gw_integral(1.5, 1.0), 0.075668, 5e-7);
  EXPECT_NEAR(gw_integral(1.5, 2.0), 0.0066482, 5e-8);
}

TEST(GwIntegrals, ClosedFormsAgreeWithQuadratureAndHypergeometricForms) {
  // n = 1 and 2 have closed forms; nudging n by 1e-9 sends the call through the general branches.
  for (double h : {-3.0, -1.0, -0.2, 0.3, 1.0, 2.5, 4.0}) {
    for (double n : {1.0, 2.0}) {
      const double exact = gw_integral(n, h);
      EXPECT_NEAR(gw_integral(n + 1e-9, h), exact, 1e-7 * exact) << "n = " << n << " h = " << h;
    }
  }
}

TEST(GwIntegrals, DerivativeIdentity) {
  // dF_n/dh = −n F_{n−1}.
  for (double h : {-1.5, 0.0, 0.8, 2.0}) {
    const double step = 1e-5;
    const double derivative = (gw_integral(1.5, h + step) - gw_integral(1.5, h - step)) / (2 * step);
    EXPECT_NEAR(derivative, -1.5 * gw_integral(0.5, h), 1e-7) << "h = " << h;
  }
}

TEST(GwIntegrals, ZerothIsTheGaussianTail) {
  EXPECT_DOUBLE_EQ(gw_integral(0.0, 0.0), 0.5);
  EXPECT_NEAR(gw_integral(0.0, -8.0), 1.0, 1e-14);
  EXPECT_GT(gw_integral(1.5, 8.0), 0.0); // deep tail still positive and finite
  EXPECT_LT(gw_integral(1.5, 8.0), 1e-15);
}

TEST(GwIntegrals, FarBelowTheMeanTheLoadIntegralIsTheMomentOfAShiftedGaussian) {
  // For h → −∞ every summit touches: F_1(h) → −h.
  EXPECT_NEAR(gw_integral(1.0, -20.0), 20.0, 1e-12);
  EXPECT_NEAR(gw_integral(1.5, -20.0), std::pow(20.0, 1.5) * (1.0 + 3.0 / (8.0 * 400.0)), 1e-3);
}
