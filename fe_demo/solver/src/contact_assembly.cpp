// Contact forces and their tangent: Gauss points of the contact faces against the rigid tool
// (rigid_contact.hpp) and, for the strip-pad pair, slave Gauss points against the master's
// quadratic faces (segment_contact.hpp). Forces act on the bodies, so they enter the residual
// R = f_int - f_contact with a minus sign, and the tangent with -df/du.
#include "fe_demo/contact/master_search.hpp"
#include "fe_demo/contact/rigid_contact.hpp"
#include "fe_demo/contact/segment_contact.hpp"
#include "fe_demo/solver/contact_pairs.hpp"

#include <deal.II/lac/full_matrix.h>

#include <variant>

namespace fe_demo::solver {
namespace {

// Quadratic shape functions of a face, nodes ordered start, end, mid; xi in [0, 1].
std::array<double, 3> face_shape(double xi) { return {(1 - xi) * (1 - 2 * xi), xi * (2 * xi - 1), 4 * xi * (1 - xi)}; }

using Tool = std::variant<contact::PunchSurface, contact::CylinderSurface, contact::PlaneSurface>;

// What a point keeps of a kernel's result: the trial state and the numbers the tables report.
template <class Result> void record(ContactPoint& p, const Result& res) {
  p.trial = res.trial;
  p.gap = res.gap;
  p.pressure = res.pressure;
  p.traction = res.traction;
  p.mu = res.mu;
  p.law_status = res.law_status;
  p.active = res.active;
  p.has_partner = true;
}

Tool current_tool(const ToolParameters& tool, const Eigen::Vector2d& displacement) {
  const Eigen::Vector2d p = Eigen::Vector2d(tool.position[0], tool.position[1]) + displacement;
  switch (tool.shape) {
  case ToolShape::punch: return contact::PunchSurface{tool.radius, p.y()};
  case ToolShape::cylinder: return contact::CylinderSurface{p, tool.radius};
  default: return contact::PlaneSurface{p.y()};
  }
}

} // namespace

std::vector<Eigen::Vector2d> ContactPairs::current_nodes(const ContactFace& f, const dealii::Vector<double>& u) const {
  std::vector<Eigen::Vector2d> x(3);
  for (unsigned a = 0; a < 3; ++a)
    x[a] = f.reference_nodes[a] + Eigen::Vector2d(u(f.dofs[2 * a]), u(f.dofs[2 * a + 1]));
  return x;
}

void ContactPairs::note_start(const dealii::Vector<double>& u) {
  const auto& quadrature = discretisation_.face_quadrature();
  for (auto& p : rigid_points_) {
    const auto x0 = current_nodes(rigid_faces_[p.face], u);
    const auto N = face_shape(quadrature.point(p.q)[0]);
    p.x_start = Eigen::Vector2d::Zero();
    for (unsigned a = 0; a < 3; ++a) p.x_start += N[a] * x0[a];
  }
}

// While the strip is released both penalties fall to zero with the release (LoadState::penalty_scale).
void ContactPairs::assemble(const dealii::Vector<double>& u, const LoadState& load, GlobalSystem& system,
                            bool with_matrix) {
  contact_on_body_.setZero();
  const double scale = load.penalty_scale;
  if (scale <= 0.0) { // the end of the release: the strip is free
    for (auto* points : {&rigid_points_, &slave_points_})
      for (auto& p : *points) {
        p.trial = contact::released(p.committed);
        p.active = false;
        p.pressure = p.traction = p.mu = 0.0;
      }
    return;
  }
  // The smoothing serves the contact edge that closes during loading; in the release, where the
  // penalties fall by decades and points only open, the plain penalty converges more surely.
  const auto normal = [&](const auto& pair) {
    return contact::NormalPenalty{scale * pair.penalty, load.releasing ? 0.0 : pair.smoothing};
  };
  if (!rigid_points_.empty()) assemble_rigid(u, load, normal(rigid_), system, with_matrix);
  if (!slave_points_.empty()) assemble_deformable(u, normal(deformable_), !load.releasing, system, with_matrix);
}

void ContactPairs::assemble_rigid(const dealii::Vector<double>& u, const LoadState& load,
                                  const contact::NormalPenalty& normal, GlobalSystem& system, bool with_matrix) {
  const Tool tool = current_tool(tool_, load.tool_displacement);
  const Eigen::Vector2d rigid_increment = load.tool_displacement - committed_tool_displacement_;
  const contact::FrictionSettings frictionless{};
  const auto& quadrature = discretisation_.face_quadrature();
  dealii::FullMatrix<double> k(6, 6);
  dealii::Vector<double> r(6);
  for (auto& p : rigid_points_) {
    const ContactFace& face = rigid_faces_[p.face];
    const auto x = current_nodes(face, u);
    const auto N = face_shape(quadrature.point(p.q)[0]);
    contact::RigidContactInput in{Eigen::Vector2d::Zero(), p.x_start, rigid_increment, p.weight, normal,
                                  activity_of(p)};
    for (unsigned a = 0; a < 3; ++a) in.x += N[a] * x[a];
    const auto& friction = p.frictional && !load.releasing ? rigid_friction_.settings : frictionless;
    const auto res =
        std::visit([&](const auto& s) { return contact::rigid_contact_point(s, in, friction, p.committed); }, tool);
    record(p, res);
    p.current_weight = p.weight; // the rigid pair integrates over the strip's reference length
    p.position = in.x;
    p.reference_position =
        N[0] * face.reference_nodes[0] + N[1] * face.reference_nodes[1] + N[2] * face.reference_nodes[2];
    if (!res.active) continue;
    contact_on_body_ += res.force;
    k = 0;
    for (unsigned a = 0; a < 3; ++a)
      for (unsigned c = 0; c < 2; ++c) {
        r(2 * a + c) = -N[a] * res.force(c);
        system.contact_force()(face.dofs[2 * a + c]) += N[a] * res.force(c);
        for (unsigned b = 0; b < 3; ++b)
          for (unsigned d = 0; d < 2; ++d) k(2 * a + c, 2 * b + d) = -N[a] * N[b] * res.dforce_dx(c, d);
      }
    system.add_local(k, r, face.dofs, with_matrix);
  }
}

void ContactPairs::assemble_deformable(const dealii::Vector<double>& u, const contact::NormalPenalty& normal,
                                       bool frictional, GlobalSystem& system, bool with_matrix) {
  const contact::FrictionSettings frictionless{};
  const auto& friction = frictional ? deformable_friction_.settings : frictionless;
  std::vector<contact::NodeTriple> segments;
  segments.reserve(master_faces_.size());
  for (const auto& f : master_faces_) {
    const auto x = current_nodes(f, u);
    segments.push_back({x[0], x[1], x[2]});
  }
  dealii::FullMatrix<double> k(12, 12);
  dealii::Vector<double> r(12);
  std::vector<dealii::types::global_dof_index> dofs(12);
  for (auto& p : slave_points_) {
    const ContactFace& face = slave_faces_[p.face];
    const auto xs = current_nodes(face, u);
    const double xi = discretisation_.face_quadrature().point(p.q)[0];
    const auto N = face_shape(xi);
    p.position = N[0] * xs[0] + N[1] * xs[1] + N[2] * xs[2];
    p.reference_position =
        N[0] * face.reference_nodes[0] + N[1] * face.reference_nodes[1] + N[2] * face.reference_nodes[2];
    const auto hit = contact::find_master_segment(p.position, segments);
    if (hit.index < 0) { // beyond the master's ends: open, spring released
      p.trial = contact::released(p.committed);
      p.active = false;
      p.has_partner = false;
      p.gap = hit.gap;
      p.pressure = p.traction = p.mu = 0.0;
      continue;
    }
    const ContactFace& master = master_faces_[static_cast<unsigned>(hit.index)];
    const contact::SegmentContactInput in{
        {xs[0], xs[1], xs[2]},
        {face.reference_nodes[0], face.reference_nodes[1], face.reference_nodes[2]},
        xi,
        segments[static_cast<unsigned>(hit.index)],
        {master.reference_nodes[0], master.reference_nodes[1], master.reference_nodes[2]},
        master.arc_offset,
        hit.index,
        hit.xi,
        p.weight,
        normal,
        activity_of(p)};
    const auto res = contact::segment_contact_point(in, friction, p.committed);
    record(p, res);
    p.current_weight = res.current_weight;
    if (!res.active) continue;
    for (unsigned i = 0; i < 6; ++i) {
      dofs[i] = face.dofs[i];
      dofs[6 + i] = master.dofs[i];
    }
    for (unsigned i = 0; i < 12; ++i) {
      r(i) = -res.force[i];
      system.contact_force()(dofs[i]) += res.force[i];
      for (unsigned j = 0; j < 12; ++j) k(i, j) = -res.dforce_du(i, j);
    }
    // A pairing outside the sparsity pattern: its tangent waits for the rebuilt pattern (Equilibrium::assemble).
    const bool in_pattern = is_coupled(p.face, static_cast<unsigned>(hit.index));
    if (with_matrix && !in_pattern) missing_couplings_.emplace_back(p.face, static_cast<unsigned>(hit.index));
    system.add_local(k, r, dofs, with_matrix && in_pattern);
  }
}

} // namespace fe_demo::solver
