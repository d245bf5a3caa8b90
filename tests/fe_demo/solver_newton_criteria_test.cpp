// The rules that end a Newton solve besides the residual tolerance (newton_criteria.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "fe_demo/solver/newton_criteria.hpp"

#include <deal.II/lac/vector.h>

namespace {

using fe_demo::solver::NewtonParameters;
using fe_demo::solver::reversal_damping;
using fe_demo::solver::StepReport;

// The rules switched off, so that each test switches on the one it checks.
NewtonParameters rules_off() {
  NewtonParameters newton;
  newton.stall_tolerance = 0.0;
  newton.give_up_after = 0;
  newton.give_up_without_new_best = 0;
  return newton;
}

StepReport report(unsigned iterations, double relative_residual) {
  StepReport rep;
  rep.iterations = iterations;
  rep.reference = 2.0e5; // N/m, the size of the strip-bending force norm
  rep.residual = relative_residual * rep.reference;
  return rep;
}

TEST(FeNewtonCriteria, StallIsAcceptedOnlyAfterItsIterationsAndWithinItsTolerance) {
  NewtonParameters newton = rules_off();
  newton.stall_tolerance = 5e-4;
  newton.stall_iterations = 10;
  EXPECT_FALSE(stalled_within_tolerance(report(9, 1e-4), newton)); // too early
  EXPECT_TRUE(stalled_within_tolerance(report(10, 1e-4), newton));
  EXPECT_TRUE(stalled_within_tolerance(report(25, 5e-4), newton)); // the bound itself
  EXPECT_FALSE(stalled_within_tolerance(report(25, 6e-4), newton));
  newton.stall_tolerance = 0.0; // off
  EXPECT_FALSE(stalled_within_tolerance(report(25, 1e-12), newton));
}

TEST(FeNewtonCriteria, GivesUpOnlyWhenTheResidualIsStillAboveHalfTheForceNorm) {
  NewtonParameters newton = rules_off();
  EXPECT_FALSE(without_progress(report(1000, 1.0), newton)); // off
  newton.give_up_after = 12;
  EXPECT_FALSE(without_progress(report(11, 1.0), newton)); // too early
  EXPECT_TRUE(without_progress(report(12, 0.9), newton));
  EXPECT_TRUE(without_progress(report(29, 0.51), newton));
  EXPECT_FALSE(without_progress(report(29, 0.49), newton)); // progress: let it run to max Newton iterations
  EXPECT_FALSE(without_progress(report(29, 5e-3), newton)); // a slow contact cycle near the answer is not cut
}

TEST(FeNewtonCriteria, CyclingIsCutWhenNoNewLowestResidualComesInItsIterations) {
  NewtonParameters newton = rules_off();
  StepReport rep;
  rep.reference = 2.0e5;
  // A cycle like the strip-bending runs': down to 1.1e3 N/m at iteration 4, then round it.
  const double residuals[] = {3e5, 7e3, 3e3, 1.7e3, 1.1e3, 3.7e3, 1.3e3, 1.4e3, 4.1e3, 1.2e3, 1.9e3};
  for (const double r : residuals) {
    note_residual(rep, r);
    EXPECT_FALSE(cycling(rep, newton)) << "off";
    ++rep.iterations;
  }
  --rep.iterations;
  EXPECT_DOUBLE_EQ(rep.best_residual, 1.1e3);
  EXPECT_EQ(rep.best_iteration, 4u);
  newton.give_up_without_new_best = 6;
  EXPECT_TRUE(cycling(rep, newton)); // iteration 10, six after the best
  newton.give_up_without_new_best = 7;
  EXPECT_FALSE(cycling(rep, newton));
  newton.give_up_without_new_best = 6;
  newton.stall_tolerance = 1e-2; // its best, 5.5e-3 of the norm, may still be accepted as stalled
  EXPECT_FALSE(cycling(rep, newton));
  newton.stall_tolerance = 5e-4;
  EXPECT_TRUE(cycling(rep, newton));
  note_residual(rep, 1.0e3); // a new best ends the count
  newton.give_up_without_new_best = 1;
  EXPECT_FALSE(cycling(rep, newton));
}

dealii::Vector<double> correction(double x, double y) {
  dealii::Vector<double> v(2);
  v(0) = x;
  v(1) = y;
  return v;
}

TEST(FeNewtonCriteria, AReversedCorrectionStartsFromHalfThePreviousStart) {
  const auto forth = correction(4e-5, 1e-6), back = correction(-4e-5, 0.0), aside = correction(1e-6, 4e-5);
  EXPECT_EQ(reversal_damping(back, forth, 1.0, true), 0.5);
  EXPECT_EQ(reversal_damping(forth, back, 0.5, true), 0.25);  // the 2-cycle goes on: halve again
  EXPECT_EQ(reversal_damping(aside, forth, 0.25, true), 1.0); // a new direction: the full step
  EXPECT_EQ(reversal_damping(forth, forth, 0.5, true), 1.0);
  EXPECT_EQ(reversal_damping(back, correction(0.0, 0.0), 1.0, true), 1.0); // no previous correction
  EXPECT_EQ(reversal_damping(back, forth, 1.0, false), 1.0);               // off
  // Near the bound: a cosine of -0.486 is not a reversal, -0.507 is.
  EXPECT_EQ(reversal_damping(correction(-1.0, 1.8), correction(1.0, 0.0), 1.0, true), 1.0);
  EXPECT_EQ(reversal_damping(correction(-1.0, 1.7), correction(1.0, 0.0), 1.0, true), 0.5);
}

} // namespace
