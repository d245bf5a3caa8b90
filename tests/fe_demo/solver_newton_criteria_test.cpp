// The rules that end a Newton solve besides the residual tolerance (newton_criteria.hpp).
#include <gtest/gtest.h>

#include "fe_demo/solver/newton_criteria.hpp"

namespace {

using fe_demo::solver::Scene;
using fe_demo::solver::StepReport;

StepReport report(unsigned iterations, double relative_residual) {
  StepReport rep;
  rep.iterations = iterations;
  rep.reference = 2.0e5;  // N/m, the size of the strip-bending force norm
  rep.residual = relative_residual * rep.reference;
  return rep;
}

TEST(FeNewtonCriteria, StallIsAcceptedOnlyAfterItsIterationsAndWithinItsTolerance) {
  Scene scene;
  scene.stall_tolerance = 5e-4;
  scene.stall_iterations = 10;
  EXPECT_FALSE(stalled_within_tolerance(report(9, 1e-4), scene));   // too early
  EXPECT_TRUE(stalled_within_tolerance(report(10, 1e-4), scene));
  EXPECT_TRUE(stalled_within_tolerance(report(25, 5e-4), scene));   // the bound itself
  EXPECT_FALSE(stalled_within_tolerance(report(25, 6e-4), scene));
  scene.stall_tolerance = 0.0;                                      // off
  EXPECT_FALSE(stalled_within_tolerance(report(25, 1e-12), scene));
}

TEST(FeNewtonCriteria, GivesUpOnlyWhenTheResidualIsStillAboveHalfTheForceNorm) {
  Scene scene;
  EXPECT_FALSE(without_progress(report(1000, 1.0), scene));  // off by default
  scene.give_up_after = 12;
  EXPECT_FALSE(without_progress(report(11, 1.0), scene));    // too early
  EXPECT_TRUE(without_progress(report(12, 0.9), scene));
  EXPECT_TRUE(without_progress(report(29, 0.51), scene));
  EXPECT_FALSE(without_progress(report(29, 0.49), scene));   // progress: let it run to max Newton iterations
  EXPECT_FALSE(without_progress(report(29, 5e-3), scene));   // a slow contact cycle near the answer is not cut
}

}  // namespace
