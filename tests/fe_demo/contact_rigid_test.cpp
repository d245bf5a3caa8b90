// fe_demo/contact: a point of the deformable body against the rigid tools. Closed forms (plane,
// Coulomb slip, stick spring), the sign of friction, the activation at g = 0, and the tangent
// against central differences on the punch nose, its flank and a cylinder, on every branch.
#include "contact_support.hpp"

#include "fe_demo/contact/rigid_contact.hpp"
#include "friction_law/errors/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fc = fe_demo::contact;
using namespace contact_test;

namespace {

constexpr double weight = 2e-4; // [m]: a 0.4 mm face, Gauss weight 1/2
constexpr double penalty = 1e9; // [Pa/m]: p = 1e5 Pa at 0.1 mm penetration

fc::RigidContactInput input_at(const Eigen::Vector2d& x, const Eigen::Vector2d& x_start,
                               const Eigen::Vector2d& rigid_increment = Eigen::Vector2d::Zero()) {
  return {x, x_start, rigid_increment, weight, {penalty, 0.0}};
}

template <class Surface>
void expect_exact_tangent(const Surface& s, const fc::RigidContactInput& in, const fc::FrictionSettings& f,
                          const fc::ContactPointState& committed, double h, const std::string& what) {
  const fc::RigidContactResult r = fc::rigid_contact_point(s, in, f, committed);
  ASSERT_TRUE(r.active) << what;
  auto force = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    fc::RigidContactInput moved = in;
    moved.x = x;
    return fc::rigid_contact_point(s, moved, f, committed).force;
  };
  const Eigen::MatrixXd numerical = central_jacobian(force, in.x, h);
  EXPECT_LT(relative_error(r.dforce_dx, numerical), 1e-6) << what << "\nexact\n"
                                                          << r.dforce_dx << "\nnumerical\n"
                                                          << numerical;
}

// A point 0.1 mm inside the punch nose at 35 degrees from the tip whose motion relative to the
// punch over the increment is `slip` along the tangent (the punch itself moved 10 um down).
const fc::PunchSurface punch{5e-3, 0.0};
fc::RigidContactInput nose_point(double slip) {
  const double a = 0.61, r = punch.nose_radius - 1e-4;
  const Eigen::Vector2d x{r * std::sin(a), punch.centre_y() - r * std::cos(a)};
  const Eigen::Vector2d t{-std::cos(a), -std::sin(a)}; // (n_y, -n_x) of n = (sin a, -cos a)
  const Eigen::Vector2d stroke{0.0, -1e-5};
  return input_at(x, x - slip * t - stroke, stroke);
}
fc::RigidContactInput flank_point(double slip) {
  const Eigen::Vector2d x{punch.nose_radius - 1e-4, punch.centre_y() + 2e-3};
  const Eigen::Vector2d t{0.0, -1.0};
  const Eigen::Vector2d stroke{0.0, -1e-5};
  return input_at(x, x - slip * t - stroke, stroke);
}

int branch_of(const fc::RigidContactResult& r) {
  return r.trial.slip.sliding ? FRICTION_LAW_BRANCH_SLIP : FRICTION_LAW_BRANCH_STICK;
}

TEST(FeContactRigid, FrictionlessPlaneIsThePenaltySpring) {
  const fc::PlaneSurface die{0.001};
  const double d = 3e-5;
  const Eigen::Vector2d x{0.02, 0.001 - d};
  const fc::RigidContactResult r = fc::rigid_contact_point(die, input_at(x, x), fc::FrictionSettings{}, {});
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.gap, -d, 1e-18);
  EXPECT_NEAR(r.pressure, penalty * d, 1e-9 * penalty * d);
  EXPECT_NEAR(r.force.x(), 0.0, 1e-300);
  EXPECT_NEAR(r.force.y(), weight * penalty * d, 1e-9 * weight * penalty * d);
  EXPECT_EQ(r.dforce_dx(0, 0), 0.0);
  EXPECT_EQ(r.dforce_dx(0, 1), 0.0);
  EXPECT_EQ(r.dforce_dx(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(r.dforce_dx(1, 1), -weight * penalty); // pushing deeper raises the force
}

TEST(FeContactRigid, ZeroGapIsActiveWithThePenaltyStiffness) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::PlaneSurface die{0.0};
  const Eigen::Vector2d x{0.01, 0.0};
  const fc::RigidContactResult r =
      fc::rigid_contact_point(die, input_at(x, x - Eigen::Vector2d{1e-6, 0.0}), settings_for(law.get()), {});
  EXPECT_TRUE(r.active);
  EXPECT_TRUE(r.trial.active);
  EXPECT_EQ(r.pressure, 0.0);
  EXPECT_EQ(r.force.norm(), 0.0);
  EXPECT_DOUBLE_EQ(r.dforce_dx(1, 1), -weight * penalty);
}

TEST(FeContactRigid, SeparatedPointReleasesItsSpring) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  fc::ContactPointState committed;
  committed.active = true;
  committed.slip.elastic_slip[0] = 1e-10;
  committed.slip.sliding = 1;
  committed.slip.accumulated_slip = 2e-6;
  committed.slip.dissipation = 0.5;
  const Eigen::Vector2d x{0.01, 1e-7};
  const fc::RigidContactResult r =
      fc::rigid_contact_point(fc::PlaneSurface{0.0}, input_at(x, x), settings_for(law.get()), committed);
  EXPECT_FALSE(r.active);
  EXPECT_NEAR(r.gap, 1e-7, 1e-22);
  EXPECT_EQ(r.force.norm(), 0.0);
  EXPECT_EQ(r.dforce_dx.norm(), 0.0);
  EXPECT_FALSE(r.trial.active);
  EXPECT_EQ(r.trial.slip.elastic_slip[0], 0.0);
  EXPECT_EQ(r.trial.slip.sliding, 0);
  EXPECT_EQ(r.trial.slip.accumulated_slip, 2e-6);
  EXPECT_EQ(r.trial.slip.dissipation, 0.5);
}

TEST(FeContactRigid, FrictionOpposesTheSlipAndDissipates) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::FrictionSettings f = settings_for(law.get());
  const fc::PlaneSurface die{0.0};
  const double d = 1e-4, slide = 2e-5;
  // The body point moves +x over a fixed plane ...
  const Eigen::Vector2d x{0.01, -d};
  const fc::RigidContactResult moving =
      fc::rigid_contact_point(die, input_at(x, x - Eigen::Vector2d{slide, 0.0}), f, {});
  EXPECT_NEAR(moving.slip_increment, slide, 1e-18);
  EXPECT_LT(moving.force.x(), 0.0);
  EXPECT_NEAR(-moving.force.x(), 0.3 * moving.force.y(), 1e-12 * moving.force.y());
  EXPECT_LT(moving.force.x() * slide, 0.0); // friction does negative work on the body
  EXPECT_GT(moving.dissipation_increment, 0.0);
  EXPECT_GT(moving.trial.slip.dissipation, 0.0);
  // ... or the plane moves -x under a fixed point: the same relative slip, the body is dragged -x.
  const fc::RigidContactResult dragged =
      fc::rigid_contact_point(die, input_at(x, x, Eigen::Vector2d{-slide, 0.0}), f, {});
  EXPECT_NEAR(dragged.slip_increment, slide, 1e-18);
  EXPECT_DOUBLE_EQ(dragged.force.x(), moving.force.x());
  // On the nose: the tangential force is against the relative motion too.
  const fc::RigidContactInput nose = nose_point(3e-5);
  const fc::RigidContactResult r = fc::rigid_contact_point(punch, nose, f, {});
  const Eigen::Vector2d relative = nose.x - nose.x_start - nose.rigid_increment;
  EXPECT_LT(r.force.dot(r.tangent) * relative.dot(r.tangent), 0.0);
  EXPECT_GT(r.force.dot(r.normal), 0.0); // contact pushes the body away from the tool
  EXPECT_GT(r.dissipation_increment, 0.0);
}

TEST(FeContactRigid, CoulombGrossSlipIsMuTimesPressure) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::RigidContactResult r = fc::rigid_contact_point(punch, nose_point(-4e-5), settings_for(law.get()), {});
  EXPECT_EQ(branch_of(r), FRICTION_LAW_BRANCH_SLIP);
  EXPECT_NEAR(std::abs(r.traction) / r.pressure, 0.3, 0.3e-12);
  EXPECT_NEAR(std::abs(r.force.dot(r.tangent)) / r.force.dot(r.normal), 0.3, 0.3e-12);
  EXPECT_DOUBLE_EQ(r.mu, 0.3);
}

TEST(FeContactRigid, StickIsTheTangentialSpring) {
  const double d = 1e-4, p = penalty * d;
  const fc::PlaneSurface die{0.0};
  const Eigen::Vector2d x{0.01, -d};
  // With the law's limiting displacement: k_t = tau_s/delta_l.
  const fc::LawHandle law = fc::load_law(power_law_file, true);
  const friction_law_evaluation e = evaluate(law.get(), p);
  const double slip = 0.3 * e.delta_l;
  const fc::RigidContactResult r =
      fc::rigid_contact_point(die, input_at(x, x - Eigen::Vector2d{slip, 0.0}), settings_for(law.get()), {});
  EXPECT_EQ(branch_of(r), FRICTION_LAW_BRANCH_STICK);
  EXPECT_NEAR(r.traction, e.tau_s / e.delta_l * r.slip_increment, 1e-9 * r.traction);
  EXPECT_NEAR(r.trial.slip.elastic_slip[0], r.slip_increment, 1e-20);
  // Without it: k_t = tau_s/delta_min.
  const fc::LawHandle bare = fc::load_law(power_law_file, false);
  const double delta_min = 5e-6;
  const fc::RigidContactResult b = fc::rigid_contact_point(die, input_at(x, x - Eigen::Vector2d{1e-6, 0.0}),
                                                           settings_for(bare.get(), delta_min), {});
  EXPECT_EQ(branch_of(b), FRICTION_LAW_BRANCH_STICK);
  EXPECT_NEAR(b.traction, e.tau_s / delta_min * b.slip_increment, 1e-9 * b.traction);
}

TEST(FeContactRigid, TangentIsExactFrictionless) {
  const fc::FrictionSettings none{};
  expect_exact_tangent(punch, nose_point(1e-5), none, {}, 1e-9, "nose");
  expect_exact_tangent(punch, flank_point(1e-5), none, {}, 1e-9, "flank");
  const fc::CylinderSurface roller{{0.0, -5e-3}, 5e-3};
  const Eigen::Vector2d x{3e-3, -5e-3 + 3.9e-3};
  expect_exact_tangent(roller, input_at(x, x), none, {}, 1e-9, "cylinder");
}

TEST(FeContactRigid, TangentIsExactCoulomb) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  // Stick needs a spring soft enough to stay stuck over the differences: delta_min = 0.1 mm.
  const fc::FrictionSettings stick = settings_for(law.get(), 1e-4);
  const fc::FrictionSettings slip = settings_for(law.get());
  fc::ContactPointState committed;
  committed.active = true;
  committed.slip.elastic_slip[0] = 1e-5;
  for (const auto& [name, in] : {std::pair{"nose", nose_point(3e-5)}, std::pair{"flank", flank_point(3e-5)}}) {
    const fc::RigidContactResult st = fc::rigid_contact_point(punch, in, stick, committed);
    ASSERT_EQ(branch_of(st), FRICTION_LAW_BRANCH_STICK) << name;
    expect_exact_tangent(punch, in, stick, committed, 1e-9, std::string(name) + " stick");
    const fc::RigidContactResult sl = fc::rigid_contact_point(punch, in, slip, committed);
    ASSERT_EQ(branch_of(sl), FRICTION_LAW_BRANCH_SLIP) << name;
    expect_exact_tangent(punch, in, slip, committed, 1e-9, std::string(name) + " slip");
  }
}

TEST(FeContactRigid, TangentIsExactPowerLaw) {
  // tau_s(p) and delta_l(p) both vary with the pressure: dk_t/dp enters the stick tangent.
  const fc::LawHandle law = fc::load_law(power_law_file, true);
  const fc::FrictionSettings f = settings_for(law.get());
  const double delta_l = evaluate(law.get(), penalty * 1e-4).delta_l; // ~0.5 um
  fc::ContactPointState committed;
  committed.active = true;
  committed.slip.elastic_slip[0] = -0.2 * delta_l;
  for (const auto& [name, in] :
       {std::pair{"nose", nose_point(0.6 * delta_l)}, std::pair{"flank", flank_point(0.6 * delta_l)}}) {
    const fc::RigidContactResult st = fc::rigid_contact_point(punch, in, f, committed);
    ASSERT_EQ(branch_of(st), FRICTION_LAW_BRANCH_STICK) << name;
    ASSERT_NE(st.traction, 0.0);
    expect_exact_tangent(punch, in, f, committed, 1e-10, std::string(name) + " stick");
  }
  for (const auto& [name, in] :
       {std::pair{"nose", nose_point(5 * delta_l)}, std::pair{"flank", flank_point(-5 * delta_l)}}) {
    const fc::RigidContactResult sl = fc::rigid_contact_point(punch, in, f, committed);
    ASSERT_EQ(branch_of(sl), FRICTION_LAW_BRANCH_SLIP) << name;
    expect_exact_tangent(punch, in, f, committed, 1e-9, std::string(name) + " slip");
  }
}

// A point 0.5 um into a plane with the penalty smoothed over 2 um (normal_penalty.hpp): the
// quadratic pressure, and its tangent still exact with Coulomb sliding.
TEST(FeContactRigid, SmoothedPenaltyGivesTheQuadraticPressureAndAnExactTangent) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const double s = 2e-6, d = 0.5e-6;
  const Eigen::Vector2d x{0.01, -d};
  fc::RigidContactInput in = input_at(x, x - Eigen::Vector2d{1e-5, 0.0});
  in.normal.smoothing = s;
  fc::ContactPointState committed;
  committed.active = true;
  const fc::RigidContactResult r =
      fc::rigid_contact_point(fc::PlaneSurface{0.0}, in, settings_for(law.get()), committed);
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.pressure, penalty * d * d / (2 * s), 1e-9 * penalty * d);
  EXPECT_NEAR(r.dforce_dx(1, 1), -weight * penalty * d / s, 1e-9 * weight * penalty);
  EXPECT_EQ(branch_of(r), FRICTION_LAW_BRANCH_SLIP);
  expect_exact_tangent(fc::PlaneSurface{0.0}, in, settings_for(law.get()), committed, 1e-10, "smoothed, sliding");
}

TEST(FeContactRigid, BadInputIsRefused) {
  const Eigen::Vector2d x{0.01, -1e-5};
  fc::RigidContactInput in = input_at(x, x);
  in.normal.penalty = 0.0;
  EXPECT_THROW(fc::rigid_contact_point(fc::PlaneSurface{0.0}, in, {}, {}), friction_law::InputError);
  in = input_at(x, x);
  in.x_start.x() = NAN;
  EXPECT_THROW(fc::rigid_contact_point(fc::PlaneSurface{0.0}, in, {}, {}), friction_law::InputError);
  EXPECT_THROW(fc::rigid_contact_point(fc::PunchSurface{-1.0, 0.0}, input_at(x, x), {}, {}), friction_law::InputError);
  in = input_at(x, x);
  in.normal.smoothing = -1e-6;
  EXPECT_THROW(fc::rigid_contact_point(fc::PlaneSurface{0.0}, in, {}, {}), friction_law::InputError);
}

} // namespace

// While the solver holds the contact set (contact_activity.hpp), a held-closed point keeps the
// penalty spring across g = 0 (a tensile pressure, no friction) and a held-open point carries
// nothing however deep it is: the force is then a smooth function of x on either side.
TEST(FeContactRigid, HeldClosedPointPullsWithThePenaltyAndNoFriction) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::PlaneSurface die{0.0};
  const double g = 2e-6;
  const Eigen::Vector2d x{0.01, g};
  fc::RigidContactInput in = input_at(x, x - Eigen::Vector2d{1e-6, 0.0});
  in.activity = fc::Activity::held_closed;
  const fc::RigidContactResult r = fc::rigid_contact_point(die, in, settings_for(law.get()), {});
  ASSERT_TRUE(r.active);
  EXPECT_DOUBLE_EQ(r.pressure, -penalty * g);
  EXPECT_EQ(r.traction, 0.0);
  EXPECT_DOUBLE_EQ(r.force.y(), -weight * penalty * g); // pulls the body back onto the die
  EXPECT_EQ(r.force.x(), 0.0);
  EXPECT_DOUBLE_EQ(r.dforce_dx(1, 1), -weight * penalty);
  EXPECT_EQ(r.mu, 0.0);
}

TEST(FeContactRigid, HeldOpenPointCarriesNothingWhenPenetrating) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::PlaneSurface die{0.0};
  const Eigen::Vector2d x{0.01, -5e-6};
  fc::RigidContactInput in = input_at(x, x);
  in.activity = fc::Activity::held_open;
  const fc::RigidContactResult r = fc::rigid_contact_point(die, in, settings_for(law.get()), {});
  EXPECT_FALSE(r.active);
  EXPECT_DOUBLE_EQ(r.gap, -5e-6); // the gap is still measured: the solver checks the held state with it
  EXPECT_EQ(r.force.norm(), 0.0);
  EXPECT_EQ(r.dforce_dx.norm(), 0.0);
}
