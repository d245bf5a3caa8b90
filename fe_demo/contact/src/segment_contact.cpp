#include "fe_demo/contact/segment_contact.hpp"

#include "fe_demo/contact/contact_activity.hpp"
#include "friction_law/errors/input_error.hpp"
#include "quadratic_segment.hpp"

#include <cmath>
#include <string>

namespace fe_demo::contact {
namespace {

using D = Dual<segment_dofs>;
constexpr int master_first_dof = 6;

void require_finite(const char* parameter, double value) {
  if (!std::isfinite(value)) throw friction_law::InputError(parameter, value, "finite");
}

void require_finite(const char* parameter, const NodeTriple& nodes) {
  for (const Eigen::Vector2d& node : nodes)
    for (int i = 0; i < 2; ++i) require_finite(parameter, node[i]);
}

SegmentNodes<double> plain_nodes(const NodeTriple& nodes) {
  return {to_vec2(nodes[0]), to_vec2(nodes[1]), to_vec2(nodes[2])};
}

void validate(const SegmentContactInput& in) {
  require_finite("slave node coordinate (m)", in.slave_nodes);
  require_finite("slave reference node coordinate (m)", in.slave_reference_nodes);
  require_finite("master node coordinate (m)", in.master_nodes);
  require_finite("master reference node coordinate (m)", in.master_reference_nodes);
  require_finite("master reference offset (m)", in.master_reference_offset);
  require_finite("master xi guess", in.master_xi_guess);
  friction_law::require_in_range("slave xi", in.slave_xi, 0.0, 1.0);
  friction_law::require_positive("contact weight (m)", in.weight);
  friction_law::require_positive("penalty (Pa/m)", in.normal.penalty);
  friction_law::require_non_negative("penalty smoothing (m)", in.normal.smoothing);
  friction_law::require_positive("master reference chord length (m)",
                                 reference_chord_length(in.master_reference_nodes));
  friction_law::require_positive("slave reference chord length (m)", reference_chord_length(in.slave_reference_nodes));
}

// Node a's coordinates are the variables first_dof + 2a (x) and first_dof + 2a + 1 (y).
SegmentNodes<D> dual_nodes(const NodeTriple& nodes, int first_dof) {
  SegmentNodes<D> out;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector2d& y = nodes[static_cast<std::size_t>(a)];
    out[static_cast<std::size_t>(a)] = {D::variable(y.x(), first_dof + 2 * a),
                                        D::variable(y.y(), first_dof + 2 * a + 1)};
  }
  return out;
}

// The converged parameter, made a function of the 12 node coordinates: each Newton step at the
// root maps the gradient to -(d r/d u)/r' (implicit function theorem) whatever it came in with;
// the second step removes what the double iteration's last rounding left.
D differentiable_projection(const SegmentNodes<D>& master, const Vec2<D>& slave_point, double xi) {
  D x = D::constant(xi);
  for (int step = 0; step < 2; ++step)
    x = x - projection_residual(master, slave_point, x) / projection_slope(master, slave_point, x);
  return x;
}

double converged_projection(const SegmentContactInput& in) {
  const SegmentNodes<double> master = plain_nodes(in.master_nodes);
  const Vec2<double> slave_point = segment_point(plain_nodes(in.slave_nodes), in.slave_xi);
  const std::optional<double> xi = project_onto_segment(master, slave_point, in.master_xi_guess);
  if (!xi)
    throw friction_law::NumericalError(
        "segment contact: no closest point of the slave point (" + friction_law::format_number(slave_point.x) + ", " +
        friction_law::format_number(slave_point.y) + ") m on master segment " + std::to_string(in.master_segment) +
        " from xi = " + friction_law::format_number(in.master_xi_guess));
  return *xi;
}

template <Scalar S> S reference_coordinate(const SegmentNodes<double>& X, double offset, const S& xi) {
  const Vec2<double> chord = X[1] - X[0];
  const Vec2<double> e = chord / norm(chord);
  return offset + dot(segment_point(X, xi) - X[0], e);
}

// The master geometry at the projection, all as functions of the 12 coordinates.
struct MasterFrame {
  D xi;
  D gap;
  Vec2<D> normal;
  Vec2<D> tangent;
  D coordinate; // S(xi_m)
  D stretch;    // lambda = |x_m'|/|X_m'|
};

// lambda_s = |x_s'(xi_s)|/|X_s'(xi_s)|: the slave face's current length per reference length.
D slave_stretch(const SegmentContactInput& in) {
  const SegmentNodes<D> slave = dual_nodes(in.slave_nodes, 0);
  return norm(segment_derivative(slave, in.slave_xi)) /
         norm(segment_derivative(plain_nodes(in.slave_reference_nodes), in.slave_xi));
}

MasterFrame master_frame(const SegmentContactInput& in, const Vec2<D>& slave_point) {
  const SegmentNodes<D> master = dual_nodes(in.master_nodes, master_first_dof);
  const SegmentNodes<double> reference = plain_nodes(in.master_reference_nodes);
  MasterFrame f;
  f.xi = differentiable_projection(master, slave_point, converged_projection(in));
  const Vec2<D> dx = segment_derivative(master, f.xi);
  const D reference_length = norm(segment_derivative(reference, f.xi));
  if (!(norm(dx).value > 0.0) || !(reference_length.value > 0.0) || !all_finite(f.xi))
    throw friction_law::NumericalError("segment contact: master segment " + std::to_string(in.master_segment) +
                                       " is degenerate at xi = " + friction_law::format_number(f.xi.value) +
                                       " (dx/dxi = 0 in the current or the reference configuration)");
  f.normal = segment_normal(dx);
  f.tangent = rotate_right(f.normal);
  f.gap = dot(f.normal, slave_point - segment_point(master, f.xi));
  f.coordinate = reference_coordinate(reference, in.master_reference_offset, f.xi);
  f.stretch = norm(dx) / reference_length;
  return f;
}

// Slave node a gets N_a(xi_s) F, master node b gets -N_b(xi_m) F.
void scatter(const Vec2<D>& F, double slave_xi, const D& master_xi, SegmentContactResult& r) {
  const std::array<double, 3> Ns = shape_values(slave_xi);
  const std::array<D, 3> Nm = shape_values(master_xi);
  for (std::size_t a = 0; a < 3; ++a) {
    const std::array<D, 4> parts{Ns[a] * F.x, Ns[a] * F.y, -(Nm[a] * F.x), -(Nm[a] * F.y)};
    const std::array<std::size_t, 4> rows{2 * a, 2 * a + 1, 6 + 2 * a, 6 + 2 * a + 1};
    for (std::size_t k = 0; k < 4; ++k) {
      r.force[rows[k]] = parts[k].value;
      for (int j = 0; j < segment_dofs; ++j)
        r.dforce_du(static_cast<int>(rows[k]), j) = parts[k].grad[static_cast<std::size_t>(j)];
    }
  }
}

void require_finite_result(const SegmentContactResult& r) {
  bool finite = r.dforce_du.allFinite() && std::isfinite(r.gap) && std::isfinite(r.pressure) &&
                std::isfinite(r.traction) && std::isfinite(r.slip_increment) && std::isfinite(r.master_xi) &&
                r.normal.allFinite() && std::isfinite(r.trial.master_coordinate);
  for (double f : r.force) finite = finite && std::isfinite(f);
  if (!finite)
    throw friction_law::NumericalError("segment contact on master segment " + std::to_string(r.trial.master_segment) +
                                       ": non-finite force or tangent (degenerate master segment?) at gap " +
                                       friction_law::format_number(r.gap) + " m");
}

} // namespace

double reference_chord_length(const NodeTriple& reference_nodes) {
  return (reference_nodes[1] - reference_nodes[0]).norm();
}

SegmentContactResult segment_contact_point(const SegmentContactInput& in, const FrictionSettings& friction,
                                           const ContactPointState& committed) {
  validate(in);
  const Vec2<D> slave_point = segment_point(dual_nodes(in.slave_nodes, 0), in.slave_xi);
  const MasterFrame m = master_frame(in, slave_point);

  SegmentContactResult r{};
  r.force.fill(0.0);
  r.dforce_du.setZero();
  r.gap = m.gap.value;
  r.master_xi = m.xi.value;
  r.normal = value_of(m.normal);
  r.tangent = value_of(m.tangent);
  r.law_status = FRICTION_LAW_OK;
  r.trial = released(committed);
  r.trial.master_segment = in.master_segment;
  r.trial.master_coordinate = m.coordinate.value;
  if (!is_closed(m.gap.value, in.activity)) {
    require_finite_result(r);
    return r;
  }

  const D pressure = normal_pressure(m.gap, in.normal); // < 0 only when held closed
  const D slip = committed.active ? m.stretch * (m.coordinate - committed.master_coordinate) : D::constant(0.0);
  const FrictionResponse f = update_friction(friction, pressure.value, slip.value, committed.slip);
  const D tau = traction_dual(f, pressure, slip);
  const D length = in.weight * slave_stretch(in);
  scatter(length * (pressure * m.normal - tau * m.tangent), in.slave_xi, m.xi, r);

  r.pressure = pressure.value;
  r.traction = f.traction;
  r.slip_increment = slip.value;
  r.active = true;
  r.trial.slip = f.state;
  r.trial.active = true;
  r.law_status = f.law_status;
  r.mu = f.mu;
  r.dissipation_increment = f.dissipation_increment;
  r.current_weight = length.value;
  require_finite_result(r);
  return r;
}

} // namespace fe_demo::contact
