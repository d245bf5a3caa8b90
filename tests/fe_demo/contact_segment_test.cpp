// fe_demo/contact: a slave quadrature point against a deformable quadratic master segment and
// the master search. Closed forms on straight segments (gap, xi, stretch, equal pressures of a
// patch), action-reaction, the sign of friction, and the 12x12 tangent against central
// differences on a curved segment, on every branch.
#include "contact_support.hpp"

#include "fe_demo/contact/master_search.hpp"
#include "fe_demo/contact/segment_contact.hpp"
#include "friction_law/errors/input_error.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace fc = fe_demo::contact;
using namespace contact_test;
using Eigen::Vector2d;

namespace {

constexpr double weight = 2e-4;                             // [m]
constexpr double penalty = 1e9;                             // [Pa/m]
constexpr double offset = 0.05;                             // S at the master segment's start [m]
constexpr double gauss_1 = 0.5 - 0.5 / std::numbers::sqrt3; // first 2-point Gauss point on [0, 1]

using Dofs = Eigen::Matrix<double, fc::segment_dofs, 1>;

Dofs dofs_of(const fc::SegmentContactInput& in) {
  Dofs u;
  for (int a = 0; a < 3; ++a) {
    u.segment<2>(2 * a) = in.slave_nodes[a];
    u.segment<2>(6 + 2 * a) = in.master_nodes[a];
  }
  return u;
}

fc::SegmentContactInput with_dofs(fc::SegmentContactInput in, const Eigen::VectorXd& u) {
  for (int a = 0; a < 3; ++a) {
    in.slave_nodes[a] = u.segment<2>(2 * a);
    in.master_nodes[a] = u.segment<2>(6 + 2 * a);
  }
  return in;
}

Eigen::VectorXd force_vector(const fc::SegmentContactResult& r) {
  return Eigen::Map<const Eigen::VectorXd>(r.force.data(), fc::segment_dofs);
}

fc::SegmentContactInput make_input(const fc::NodeTriple& slave, double slave_xi, const fc::NodeTriple& master,
                                   const fc::NodeTriple& reference, double xi_guess = 0.5) {
  return {slave, slave, slave_xi, master, reference, offset, 3, xi_guess, weight, {penalty, 0.0}}; // slave unstretched
}

Vector2d slave_point(const fc::NodeTriple& y, double xi) {
  return (1 - xi) * (1 - 2 * xi) * y[0] + xi * (2 * xi - 1) * y[1] + 4 * xi * (1 - xi) * y[2];
}

// A die surface (master, normal up) curved and stretched from its straight reference, and a
// curved slave face placed so that its first Gauss point penetrates by `penetration`.
fc::SegmentContactInput curved_case(double penetration) {
  const fc::NodeTriple reference{Vector2d{0.0, 0.0}, Vector2d{0.02, 0.0}, Vector2d{0.01, 0.0}};
  const fc::NodeTriple master{Vector2d{2e-4, -1e-4}, Vector2d{0.0205, 3e-4}, Vector2d{0.011, 9e-4}};
  fc::NodeTriple slave{Vector2d{0.004, 0.0}, Vector2d{0.012, 3e-4}, Vector2d{0.0082, 2e-4}};
  const Vector2d xs = slave_point(slave, gauss_1);
  const fc::MasterSegmentHit hit = fc::find_master_segment(xs, std::vector<fc::NodeTriple>{master});
  EXPECT_EQ(hit.index, 0);
  const Vector2d dx = (4 * hit.xi - 3) * master[0] + (4 * hit.xi - 1) * master[1] + (4 - 8 * hit.xi) * master[2];
  const Vector2d n = Vector2d{-dx.y(), dx.x()}.normalized();
  for (Vector2d& y : slave) y += (-penetration - hit.gap) * n; // along n: the projection stays put
  return make_input(slave, gauss_1, master, reference, hit.xi);
}

// S(xi_m) of the point now, read from a first-contact call.
double current_coordinate(const fc::SegmentContactInput& in) {
  return fc::segment_contact_point(in, {}, {}).trial.master_coordinate;
}

fc::ContactPointState in_contact_at(double master_coordinate, double elastic_slip = 0.0) {
  fc::ContactPointState s;
  s.active = true;
  s.master_coordinate = master_coordinate;
  s.master_segment = 3;
  s.slip.elastic_slip[0] = elastic_slip;
  return s;
}

void expect_exact_tangent(const fc::SegmentContactInput& in, const fc::FrictionSettings& f,
                          const fc::ContactPointState& committed, double h, const std::string& what) {
  const fc::SegmentContactResult r = fc::segment_contact_point(in, f, committed);
  ASSERT_TRUE(r.active) << what;
  auto force = [&](const Eigen::VectorXd& u) {
    return force_vector(fc::segment_contact_point(with_dofs(in, u), f, committed));
  };
  const Eigen::MatrixXd numerical = central_jacobian(force, dofs_of(in), h);
  EXPECT_LT(relative_error(r.dforce_du, numerical), 1e-6) << what;
}

int branch_of(const fc::SegmentContactResult& r) {
  return r.trial.slip.sliding ? FRICTION_LAW_BRANCH_SLIP : FRICTION_LAW_BRANCH_STICK;
}

// The curved case 0.4 um deep with the penalty smoothed over 2 um (normal_penalty.hpp): the
// quadratic pressure, and the tangent exact in stick and in slip.
TEST(FeContactSegment, SmoothedPenaltyGivesTheQuadraticPressureAndAnExactTangent) {
  const double s = 2e-6, d = 0.4e-6;
  fc::SegmentContactInput in = curved_case(d);
  in.normal.smoothing = s;
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const double S0 = current_coordinate(in);
  const fc::SegmentContactResult stick =
      fc::segment_contact_point(in, settings_for(law.get(), 1e-4), in_contact_at(S0 - 1e-9));
  ASSERT_TRUE(stick.active);
  EXPECT_NEAR(stick.pressure, penalty * d * d / (2 * s), 1e-6 * penalty * d * d / (2 * s));
  EXPECT_EQ(branch_of(stick), FRICTION_LAW_BRANCH_STICK);
  expect_exact_tangent(in, settings_for(law.get(), 1e-4), in_contact_at(S0 - 1e-9), 1e-10, "smoothed, stick");
  const fc::SegmentContactResult slip =
      fc::segment_contact_point(in, settings_for(law.get()), in_contact_at(S0 - 1e-5));
  EXPECT_EQ(branch_of(slip), FRICTION_LAW_BRANCH_SLIP);
  expect_exact_tangent(in, settings_for(law.get()), in_contact_at(S0 - 1e-5), 1e-10, "smoothed, slip");
}

TEST(FeContactSegment, StraightMasterGivesExactGapAndXi) {
  // A straight master whose mid node is off the middle: x_m(xi) = L (0.4 xi^2 + 0.6 xi).
  const double L = 0.01, d = 2e-5, x0 = 0.0063;
  const fc::NodeTriple master{Vector2d{0, 0}, Vector2d{L, 0}, Vector2d{0.4 * L, 0}};
  const fc::NodeTriple slave{Vector2d{x0 - 1e-3, -d}, Vector2d{x0 + 1e-3, -d}, Vector2d{x0, -d}};
  const fc::SegmentContactResult r = fc::segment_contact_point(make_input(slave, 0.5, master, master), {}, {});
  const double xi = (-0.6 + std::sqrt(0.36 + 1.6 * x0 / L)) / 0.8;
  EXPECT_NEAR(r.master_xi, xi, 1e-15);
  EXPECT_EQ(r.gap, -d);
  EXPECT_EQ(r.normal, Vector2d(0.0, 1.0));
  EXPECT_EQ(r.tangent, Vector2d(1.0, 0.0));
  EXPECT_DOUBLE_EQ(r.pressure, penalty * d);
  // The slave point is the face's mid node: it gets the whole force w p n.
  EXPECT_DOUBLE_EQ(r.force[5], weight * penalty * d);
  EXPECT_EQ(r.force[1], 0.0);
  EXPECT_EQ(r.force[3], 0.0);
  const double N[3] = {(1 - xi) * (1 - 2 * xi), xi * (2 * xi - 1), 4 * xi * (1 - xi)};
  for (int b = 0; b < 3; ++b)
    EXPECT_NEAR(r.force[7 + 2 * b], -N[b] * weight * penalty * d, 1e-12 * weight * penalty * d);
}

TEST(FeContactSegment, ForcesAreActionAndReaction) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::SegmentContactInput in = curved_case(1e-4);
  const fc::SegmentContactResult r =
      fc::segment_contact_point(in, settings_for(law.get()), in_contact_at(current_coordinate(in) - 2e-5));
  ASSERT_TRUE(r.active);
  ASSERT_NE(r.traction, 0.0);
  const double scale = weight * r.pressure;
  for (int i = 0; i < 2; ++i) {
    double total = 0.0;
    for (int a = 0; a < 6; ++a) total += r.force[2 * a + i];
    EXPECT_NEAR(total, 0.0, 1e-14 * scale) << "component " << i;
  }
  // The sum is zero for every configuration, so its derivative is too; and moving all nodes
  // together changes nothing.
  const double stiffness = r.dforce_du.norm();
  for (int i = 0; i < 2; ++i) {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(fc::segment_dofs);
    for (int a = 0; a < 6; ++a) row += r.dforce_du.row(2 * a + i);
    EXPECT_LT(row.norm(), 1e-12 * stiffness);
    Dofs translation = Dofs::Zero();
    for (int a = 0; a < 6; ++a) translation[2 * a + i] = 1.0;
    EXPECT_LT((r.dforce_du * translation).norm(), 1e-12 * stiffness);
  }
}

TEST(FeContactSegment, EqualPenetrationGivesEqualPressures) {
  // A patch: a flat slave face under a straight master (mid node off the middle), turned by
  // 0 and 30 degrees; every Gauss point of the face carries the same pressure eps d.
  const double d = 3e-5;
  for (const double angle : {0.0, std::numbers::pi / 6}) {
    const Eigen::Rotation2Dd turn(angle);
    auto at = [&](double x, double y) -> Vector2d { return turn * Vector2d{x, y} + Vector2d{0.1, 0.2}; };
    const fc::NodeTriple master{at(0, 0), at(0.01, 0), at(0.0035, 0)};
    const fc::NodeTriple slave{at(0.001, -d), at(0.009, -d), at(0.005, -d)};
    for (const double xi_s : {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)}) {
      const fc::SegmentContactResult r = fc::segment_contact_point(make_input(slave, xi_s, master, master), {}, {});
      EXPECT_NEAR(r.pressure, penalty * d, 1e-9 * penalty * d) << "xi_s " << xi_s << ", angle " << angle;
      EXPECT_NEAR(r.normal.dot(turn * Vector2d{0, 1}), 1.0, 1e-14);
      Vector2d master_total = Vector2d::Zero();
      for (int b = 0; b < 3; ++b) master_total += Vector2d{r.force[6 + 2 * b], r.force[7 + 2 * b]};
      EXPECT_NEAR((master_total + weight * r.pressure * r.normal).norm(), 0.0, 1e-12 * weight * r.pressure);
    }
  }
}

TEST(FeContactSegment, ForceActsOnTheCurrentLengthOfTheSlave) {
  // The same penetration under a slave face stretched by 1.5 (a stretched rubber surface): the
  // pressure stays eps d, the force grows with the length it acts on, and the tangent keeps
  // the stretch's derivative.
  const double d = 2e-5;
  const fc::NodeTriple master{Vector2d{0, 0}, Vector2d{0.01, 0}, Vector2d{0.004, 0}};
  const fc::NodeTriple reference{Vector2d{0.004, -d}, Vector2d{0.006, -d}, Vector2d{0.005, -d}};
  const fc::NodeTriple stretched{Vector2d{0.0035, -d}, Vector2d{0.0065, -d}, Vector2d{0.005, -d}};
  for (const double xi_s : {0.5 - 0.5 * std::sqrt(0.6), 0.5}) {
    fc::SegmentContactInput in = make_input(stretched, xi_s, master, master);
    in.slave_reference_nodes = reference;
    const fc::SegmentContactResult r = fc::segment_contact_point(in, {}, {});
    EXPECT_NEAR(r.pressure, penalty * d, 1e-9 * penalty * d);
    EXPECT_NEAR(r.current_weight, 1.5 * weight, 1e-14 * weight);
    double normal_force = 0.0;
    for (int a = 0; a < 3; ++a) normal_force += r.force[2 * a + 1];
    EXPECT_NEAR(normal_force, 1.5 * weight * penalty * d, 1e-9 * weight * penalty * d) << "xi_s " << xi_s;
    expect_exact_tangent(in, {}, {}, 1e-9, "stretched slave");
  }
}

TEST(FeContactSegment, SlipIsMeasuredInCurrentLengthOfTheMaster) {
  // A master stretched uniformly by 2: a projection that moved 0.5 mm of reference length
  // along the master is 1 mm of slip.
  const fc::NodeTriple reference{Vector2d{0, 0}, Vector2d{0.01, 0}, Vector2d{0.005, 0}};
  const fc::NodeTriple master{Vector2d{0.001, 0}, Vector2d{0.021, 0}, Vector2d{0.011, 0}};
  const double d = 1e-5, x = 0.001 + 0.012; // xi = 0.6, S = offset + 6 mm
  const fc::NodeTriple slave{Vector2d{x - 1e-3, -d}, Vector2d{x + 1e-3, -d}, Vector2d{x, -d}};
  const fc::SegmentContactInput in = make_input(slave, 0.5, master, reference);
  const fc::SegmentContactResult r = fc::segment_contact_point(in, {}, in_contact_at(offset + 0.0055));
  EXPECT_NEAR(r.master_xi, 0.6, 1e-15);
  EXPECT_NEAR(r.trial.master_coordinate, offset + 0.006, 1e-15);
  EXPECT_NEAR(r.slip_increment, 1e-3, 1e-15);
}

TEST(FeContactSegment, FirstContactStartsWithoutSlip) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::SegmentContactInput in = curved_case(1e-4);
  const fc::SegmentContactResult r = fc::segment_contact_point(in, settings_for(law.get()), {});
  ASSERT_TRUE(r.active);
  EXPECT_EQ(r.slip_increment, 0.0);
  EXPECT_EQ(r.traction, 0.0);
  EXPECT_TRUE(r.trial.active);
  EXPECT_EQ(r.trial.master_segment, 3);
  EXPECT_GT(r.trial.master_coordinate, offset);
  EXPECT_LT(r.trial.master_coordinate, offset + 0.02);
  EXPECT_NEAR(r.gap, -1e-4, 1e-15);
  // The next increment measures the slip from there.
  const fc::SegmentContactResult again = fc::segment_contact_point(in, settings_for(law.get()), r.trial);
  EXPECT_NEAR(again.slip_increment, 0.0, 1e-18);
}

TEST(FeContactSegment, SeparatedPointIsInactive) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const fc::SegmentContactInput in = curved_case(-1e-6);
  fc::ContactPointState committed = in_contact_at(0.06, 1e-9);
  committed.slip.sliding = 1;
  const fc::SegmentContactResult r = fc::segment_contact_point(in, settings_for(law.get()), committed);
  EXPECT_FALSE(r.active);
  EXPECT_NEAR(r.gap, 1e-6, 1e-15);
  EXPECT_EQ(force_vector(r).norm(), 0.0);
  EXPECT_EQ(r.dforce_du.norm(), 0.0);
  EXPECT_FALSE(r.trial.active);
  EXPECT_EQ(r.trial.slip.elastic_slip[0], 0.0);
  EXPECT_EQ(r.trial.slip.sliding, 0);
}

// Held by the solver (contact_activity.hpp): closed across g = 0 with a tensile pressure, no
// friction and the exact tangent; open however deep.
TEST(FeContactSegment, HeldClosedPointPullsWithTheExactTangent) {
  const fc::LawHandle law = fc::load_law(coulomb_file);
  fc::SegmentContactInput in = curved_case(-1e-6);
  in.activity = fc::Activity::held_closed;
  const fc::ContactPointState committed = in_contact_at(current_coordinate(in) - 1e-6);
  const fc::SegmentContactResult r = fc::segment_contact_point(in, settings_for(law.get()), committed);
  ASSERT_TRUE(r.active);
  EXPECT_NEAR(r.pressure, -penalty * 1e-6, 1e-6 * penalty * 1e-6);
  EXPECT_EQ(r.traction, 0.0);
  double sum_y = 0.0;
  for (int a = 0; a < 6; ++a) sum_y += r.force[2 * a + 1];
  EXPECT_NEAR(sum_y, 0.0, 1e-12 * weight * penalty * 1e-6); // still action and reaction
  expect_exact_tangent(in, settings_for(law.get()), committed, 1e-10, "held closed at g > 0");
}

TEST(FeContactSegment, HeldOpenPointCarriesNothingWhenPenetrating) {
  fc::SegmentContactInput in = curved_case(1e-5);
  in.activity = fc::Activity::held_open;
  const fc::SegmentContactResult r = fc::segment_contact_point(in, {}, {});
  EXPECT_FALSE(r.active);
  EXPECT_NEAR(r.gap, -1e-5, 1e-14);
  EXPECT_EQ(force_vector(r).norm(), 0.0);
  EXPECT_EQ(r.dforce_du.norm(), 0.0);
}

TEST(FeContactSegment, FrictionOpposesTheSlipOverTheMaster) {
  // The slave point's projection moved +10 um along the master (t = +x) since the last step:
  // the slave is held back (-x), the master is dragged along (+x).
  const fc::LawHandle law = fc::load_law(coulomb_file);
  const double L = 0.01, d = 2e-5, x0 = 0.004;
  const fc::NodeTriple master{Vector2d{0, 0}, Vector2d{L, 0}, Vector2d{L / 2, 0}};
  const fc::NodeTriple slave{Vector2d{x0 - 1e-3, -d}, Vector2d{x0 + 1e-3, -d}, Vector2d{x0, -d}};
  const fc::SegmentContactResult r = fc::segment_contact_point(
      make_input(slave, 0.5, master, master), settings_for(law.get()), in_contact_at(offset + x0 - 1e-5));
  EXPECT_NEAR(r.slip_increment, 1e-5, 1e-17);
  EXPECT_GT(r.traction, 0.0);
  EXPECT_LT(r.force[4], 0.0);
  EXPECT_NEAR(-r.force[4], 0.3 * r.force[5], 1e-12 * r.force[5]);
  EXPECT_GT(r.force[6] + r.force[8] + r.force[10], 0.0);
  EXPECT_GT(r.dissipation_increment, 0.0);
}

TEST(FeContactSegment, TangentIsExactOnACurvedSegment) {
  const fc::SegmentContactInput in = curved_case(1e-4);
  const double S = current_coordinate(in);
  expect_exact_tangent(in, {}, {}, 1e-9, "frictionless");

  const fc::LawHandle coulomb = fc::load_law(coulomb_file);
  const fc::FrictionSettings soft = settings_for(coulomb.get(), 1e-4);
  const fc::ContactPointState near = in_contact_at(S - 3e-5, 1e-5);
  ASSERT_EQ(branch_of(fc::segment_contact_point(in, soft, near)), FRICTION_LAW_BRANCH_STICK);
  expect_exact_tangent(in, soft, near, 1e-9, "coulomb stick");
  const fc::FrictionSettings hard = settings_for(coulomb.get());
  ASSERT_EQ(branch_of(fc::segment_contact_point(in, hard, near)), FRICTION_LAW_BRANCH_SLIP);
  expect_exact_tangent(in, hard, near, 1e-9, "coulomb slip");
  expect_exact_tangent(in, hard, {}, 1e-9, "coulomb first contact");

  const fc::LawHandle power = fc::load_law(power_law_file, true);
  const fc::FrictionSettings f = settings_for(power.get());
  const double delta_l = evaluate(power.get(), penalty * 1e-4).delta_l;
  const fc::ContactPointState stuck = in_contact_at(S - 0.4 * delta_l, 0.1 * delta_l);
  const fc::SegmentContactResult st = fc::segment_contact_point(in, f, stuck);
  ASSERT_EQ(branch_of(st), FRICTION_LAW_BRANCH_STICK);
  ASSERT_GT(st.traction, 0.0);
  expect_exact_tangent(in, f, stuck, 1e-10, "power law stick");
  const fc::ContactPointState slid = in_contact_at(S + 5 * delta_l, 0.1 * delta_l);
  ASSERT_EQ(branch_of(fc::segment_contact_point(in, f, slid)), FRICTION_LAW_BRANCH_SLIP);
  expect_exact_tangent(in, f, slid, 1e-9, "power law slip");
}

TEST(FeContactSegment, BadInputIsRefused) {
  fc::SegmentContactInput in = curved_case(1e-4);
  in.slave_xi = 1.5;
  EXPECT_THROW(fc::segment_contact_point(in, {}, {}), friction_law::InputError);
  in = curved_case(1e-4);
  in.master_reference_nodes[1] = in.master_reference_nodes[0];
  EXPECT_THROW(fc::segment_contact_point(in, {}, {}), friction_law::InputError);
  in = curved_case(1e-4);
  in.master_nodes = {in.master_nodes[0], in.master_nodes[0], in.master_nodes[0]};
  EXPECT_THROW(fc::segment_contact_point(in, {}, {}), friction_law::NumericalError);
  in = curved_case(1e-4);
  in.slave_nodes[2].y() = NAN;
  EXPECT_THROW(fc::segment_contact_point(in, {}, {}), friction_law::InputError);
  in = curved_case(1e-4);
  in.slave_reference_nodes = {in.slave_nodes[0], in.slave_nodes[0], in.slave_nodes[0]};
  EXPECT_THROW(fc::segment_contact_point(in, {}, {}), friction_law::InputError);
}

// ---- the master search ----

// Three quadratic segments on the curve y = 2 mm sin(50 x), nodes on the curve.
std::vector<fc::NodeTriple> wavy_chain() {
  auto on = [](double x) { return Vector2d{x, 2e-3 * std::sin(50 * x)}; };
  std::vector<fc::NodeTriple> chain;
  for (int i = 0; i < 3; ++i) chain.push_back({on(0.01 * i), on(0.01 * (i + 1)), on(0.01 * i + 0.005)});
  return chain;
}

TEST(FeContactSearch, FindsTheSegmentUnderThePoint) {
  const std::vector<fc::NodeTriple> chain = wavy_chain();
  const Vector2d xs{0.0137, 2e-3 * std::sin(50 * 0.0137) - 5e-5};
  const fc::MasterSegmentHit hit = fc::find_master_segment(xs, chain);
  ASSERT_EQ(hit.index, 1);
  EXPECT_GT(hit.xi, 0.0);
  EXPECT_LT(hit.xi, 1.0);
  EXPECT_LT(hit.gap, 0.0); // below the curve, which faces up (nodes left to right)
  EXPECT_NEAR(hit.gap, -5e-5, 5e-6);
  // The kernel's projection agrees.
  const fc::NodeTriple slave{Vector2d{xs.x() - 1e-3, xs.y()}, Vector2d{xs.x() + 1e-3, xs.y()}, xs};
  const fc::SegmentContactResult r =
      fc::segment_contact_point(make_input(slave, 0.5, chain[1], chain[1], hit.xi), {}, {});
  EXPECT_NEAR(r.master_xi, hit.xi, 1e-12);
  EXPECT_NEAR(r.gap, hit.gap, 1e-15);
}

TEST(FeContactSearch, SharedNodesEndsAndStackedSegments) {
  const std::vector<fc::NodeTriple> chain = wavy_chain();
  // On the normal of segment 0 at the node it shares with segment 1: found, at one of their
  // ends (the end tolerance keeps the point from falling between the two).
  const fc::NodeTriple& s0 = chain[0];
  const Vector2d end_tangent = s0[0] + 3 * s0[1] - 4 * s0[2]; // dx/dxi at xi = 1
  const Vector2d end_normal = Vector2d{-end_tangent.y(), end_tangent.x()}.normalized();
  // The curve is convex there seen from outside (+n): segment 1's projection lies before its start.
  const fc::MasterSegmentHit node = fc::find_master_segment(s0[1] + 1e-4 * end_normal, chain);
  EXPECT_EQ(node.index, 0);
  EXPECT_NEAR(node.xi, 1.0, 1e-9);
  EXPECT_NEAR(node.gap, 1e-4, 1e-15);
  // Inside (-n) both projections lie on their segments and the nearer one wins.
  const fc::MasterSegmentHit inside = fc::find_master_segment(s0[1] - 1e-4 * end_normal, chain);
  EXPECT_EQ(inside.index, 1);
  EXPECT_GT(inside.gap, -1e-4);
  EXPECT_LT(inside.gap, 0.0);
  // Beyond the chain's ends: nothing.
  EXPECT_EQ(fc::find_master_segment(Vector2d{-0.005, 0.0}, chain).index, -1);
  EXPECT_EQ(fc::find_master_segment(Vector2d{0.036, 0.0}, chain).index, -1);
  EXPECT_EQ(fc::find_master_segment(Vector2d{0.01, 0.0}, {}).index, -1);
  // Two faces over the same span: the nearer one wins.
  const std::vector<fc::NodeTriple> stacked{{Vector2d{0, 0}, Vector2d{0.01, 0}, Vector2d{0.005, 0}},
                                            {Vector2d{0, 5e-3}, Vector2d{0.01, 5e-3}, Vector2d{0.005, 5e-3}}};
  const fc::MasterSegmentHit upper = fc::find_master_segment(Vector2d{0.004, 4e-3}, stacked);
  EXPECT_EQ(upper.index, 1);
  EXPECT_NEAR(upper.gap, -1e-3, 1e-15);
  EXPECT_NEAR(upper.xi, 0.4, 1e-15);
  EXPECT_THROW(fc::find_master_segment(Vector2d{NAN, 0.0}, stacked), friction_law::InputError);
}

} // namespace
