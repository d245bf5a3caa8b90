// Setting up a scene's problem: mesh, dofs, Dirichlet constraints, contact faces and points,
// the sparsity pattern with the contact couplings, and the friction laws.
#include "fe_demo/solver/mesh.hpp"
#include "fe_demo/solver/problem.hpp"

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>

namespace fe_demo::solver {
namespace {

materials::J2Parameters strip_parameters(const Scene& s) {
  // An elastic strip (plasticity off) keeps the same code with a yield stress nothing reaches.
  const double yield = s.strip.plasticity ? s.strip.yield_stress : 1e20;
  return {s.strip.youngs_modulus,
          s.strip.poisson_ratio,
          {yield, s.strip.plasticity ? s.strip.hardening_saturation : 0.0, s.strip.hardening_rate}};
}

int policy_of(const std::string& name) {
  if (name == "clamp") return FRICTION_LAW_POLICY_CLAMP;
  if (name == "extrapolate") return FRICTION_LAW_POLICY_EXTRAPOLATE;
  if (name == "error") return FRICTION_LAW_POLICY_ERROR;
  return FRICTION_LAW_POLICY_DEFAULT;
}

PairFriction load_friction(const FrictionParameters& f) {
  PairFriction pf;
  if (!f.law_file.empty()) pf.law = contact::load_law(f.law_file, f.limiting_displacement);
  pf.settings.law = pf.law.get();
  friction_law_contact_init(&pf.settings.contact, f.roughness, f.rubber_modulus);
  pf.settings.contact.policy = policy_of(f.out_of_range);
  pf.settings.contact.delta_min = f.delta_min;
  return pf;
}

bool contains(const std::vector<unsigned>& ids, unsigned id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

} // namespace

ContactProblem::ContactProblem(const Scene& scene)
    : scene_(scene), fe_(dealii::FE_Q<2>(scene.discretisation.degree), 2), dof_handler_(tria_),
      cell_quadrature_(scene.discretisation.degree + 1),
      face_quadrature_(scene.discretisation.contact_quadrature_points), strip_(strip_parameters(scene)),
      pad_(materials::NeoHookeanParameters::from_poisson(scene.pad.shear_modulus, scene.pad.poisson_ratio)) {
  materials::validate(strip_);
  setup_system();
  setup_constraints();
  setup_contact_faces();
  setup_sparsity();
  setup_friction();
}

ContactProblem::~ContactProblem() { dof_handler_.clear(); }

void ContactProblem::setup_system() {
  read_mesh(scene_.mesh_file, scene_.discretisation.refinements, tria_);
  dof_handler_.distribute_dofs(fe_);
  support_points_.resize(dof_handler_.n_dofs());
  dealii::DoFTools::map_dofs_to_support_points(dealii::MappingQ1<2>(), dof_handler_, support_points_);
  const unsigned nq = cell_quadrature_.size();
  j2_committed_.assign(tria_.n_active_cells(), {});
  for (const auto& cell : dof_handler_.active_cell_iterators())
    if (cell->material_id() == strip_material) j2_committed_[cell->active_cell_index()].resize(nq);
  j2_trial_ = j2_committed_;
  bool has_strip = false;
  strip_bottom_y_ = 1e300;
  strip_top_y_ = -1e300;
  for (const auto& cell : tria_.active_cell_iterators())
    if (cell->material_id() == strip_material) {
      has_strip = true;
      for (unsigned v = 0; v < cell->n_vertices(); ++v) {
        strip_bottom_y_ = std::min(strip_bottom_y_, cell->vertex(v)[1]);
        strip_top_y_ = std::max(strip_top_y_, cell->vertex(v)[1]);
      }
    }
  if (scene_.loading.release && !has_strip)
    throw SceneError("Loading/release: true, but the mesh has no strip (material id 1)");
  const auto n = dof_handler_.n_dofs();
  for (auto* v : {&solution_, &committed_solution_, &residual_, &internal_force_, &contact_force_, &last_increment_})
    v->reinit(n);
}

// Dirichlet dofs: "fix" ones stay at zero, "drive" ones follow the load programme. Newton works
// on increments, so every such dof is a homogeneous constraint of the linear systems.
void ContactProblem::setup_constraints() {
  const dealii::FEValuesExtractors::Scalar ux(0), uy(1);
  auto collect = [&](const std::vector<unsigned>& ids, const dealii::FEValuesExtractors::Scalar& comp, unsigned kind) {
    for (unsigned id : ids) {
      std::map<dealii::types::global_dof_index, double> values;
      dealii::VectorTools::interpolate_boundary_values(dof_handler_, static_cast<dealii::types::boundary_id>(id),
                                                       dealii::Functions::ZeroFunction<2>(2), values,
                                                       fe_.component_mask(comp));
      if (values.empty()) throw SceneError("Boundary: boundary id " + std::to_string(id) + " is not in the mesh");
      // kind 0: fixed, 1 + c: driven in component c; drive wins over fix.
      for (const auto& [dof, v] : values) fixed_dofs_[dof] = std::max(fixed_dofs_[dof], kind);
    }
  };
  collect(scene_.boundary.fix_x, ux, 0);
  collect(scene_.boundary.fix_y, uy, 0);
  collect(scene_.boundary.drive_x, ux, 1);
  collect(scene_.boundary.drive_y, uy, 2);
  constraints_.clear();
  for (const auto& [dof, kind] : fixed_dofs_) constraints_.add_line(dof);
  constraints_.close();
}

std::vector<ContactFace> ContactProblem::faces_on(const std::vector<unsigned>& ids) const {
  std::vector<ContactFace> faces;
  std::vector<dealii::types::global_dof_index> face_dofs(fe_.n_dofs_per_face());
  for (const auto& cell : dof_handler_.active_cell_iterators())
    for (unsigned f = 0; f < cell->n_faces(); ++f) {
      if (!cell->face(f)->at_boundary() || !contains(ids, cell->face(f)->boundary_id())) continue;
      cell->face(f)->get_dof_indices(face_dofs);
      const dealii::Point<2> v0 = cell->face(f)->vertex(0), v1 = cell->face(f)->vertex(1);
      ContactFace cf{cell, f, std::vector<dealii::types::global_dof_index>(6), std::vector<Eigen::Vector2d>(3), 0.0};
      for (unsigned i = 0; i < face_dofs.size(); ++i) {
        const dealii::Point<2> X = support_points_[face_dofs[i]];
        const unsigned node = X.distance(v0) < 1e-12 ? 0 : X.distance(v1) < 1e-12 ? 1 : 2;
        cf.dofs[2 * node + fe_.face_system_to_component_index(i).first] = face_dofs[i];
        cf.reference_nodes[node] = Eigen::Vector2d(X[0], X[1]);
      }
      // Outward normal = left normal of start -> end: swap when the cell lies on the left.
      const Eigen::Vector2d t = cf.reference_nodes[1] - cf.reference_nodes[0];
      const auto c = cell->center();
      const Eigen::Vector2d out = cf.reference_nodes[2] - Eigen::Vector2d(c[0], c[1]);
      if (Eigen::Vector2d(-t.y(), t.x()).dot(out) < 0) {
        std::swap(cf.reference_nodes[0], cf.reference_nodes[1]);
        std::swap(cf.dofs[0], cf.dofs[2]);
        std::swap(cf.dofs[1], cf.dofs[3]);
      }
      faces.push_back(std::move(cf));
    }
  return faces;
}

void ContactProblem::setup_contact_faces() {
  const auto& rc = scene_.rigid_contact;
  const auto& dc = scene_.deformable_contact;
  const bool any_contact =
      !rc.frictional_boundaries.empty() || !rc.frictionless_boundaries.empty() || dc.slave_boundary >= 0;
  if (any_contact && scene_.discretisation.degree != 2)
    throw SceneError("Discretisation/degree: " + std::to_string(scene_.discretisation.degree) +
                     "; contact needs quadratic faces (degree 2)");
  std::vector<unsigned> rigid_ids = rc.frictional_boundaries;
  rigid_ids.insert(rigid_ids.end(), rc.frictionless_boundaries.begin(), rc.frictionless_boundaries.end());
  rigid_faces_ = faces_on(rigid_ids);
  auto add_points = [&](const std::vector<ContactFace>& faces, std::vector<ContactPoint>& points, bool rigid) {
    for (unsigned f = 0; f < faces.size(); ++f) {
      const double length = (faces[f].reference_nodes[1] - faces[f].reference_nodes[0]).norm();
      const auto id = faces[f].cell->face(faces[f].face_no)->boundary_id();
      for (unsigned q = 0; q < face_quadrature_.size(); ++q) {
        ContactPoint p;
        p.face = f;
        p.q = q;
        p.weight = face_quadrature_.weight(q) * length;
        p.element_size = length;
        p.frictional = rigid ? contains(rc.frictional_boundaries, id) : true;
        points.push_back(p);
      }
    }
  };
  rigid_points_.clear();
  add_points(rigid_faces_, rigid_points_, true);
  slave_points_.clear();
  if (dc.slave_boundary >= 0) {
    slave_faces_ = faces_on({static_cast<unsigned>(dc.slave_boundary)});
    master_faces_ = faces_on({static_cast<unsigned>(dc.master_boundary)});
    if (slave_faces_.empty() || master_faces_.empty())
      throw SceneError("Deformable contact: slave boundary " + std::to_string(dc.slave_boundary) +
                       " or master boundary " + std::to_string(dc.master_boundary) + " has no faces in the mesh");
    // The master coordinate S is the reference x: the master boundary must be straight along x.
    for (auto& f : master_faces_) {
      for (const auto& X : f.reference_nodes)
        if (std::abs(X.y() - master_faces_.front().reference_nodes[0].y()) > 1e-12)
          throw SceneError("Deformable contact/master boundary: must be straight along x in the mesh");
      // S = X . e along the unit chord e: continuous across faces for either orientation.
      const Eigen::Vector2d e = (f.reference_nodes[1] - f.reference_nodes[0]).normalized();
      f.arc_offset = f.reference_nodes[0].dot(e);
    }
    add_points(slave_faces_, slave_points_, false);
  }
  point_was_out_of_range_.assign(rigid_points_.size() + slave_points_.size(), 0);
}

// The cell couplings plus, for each slave face, the master faces it may touch. A slave face
// starts coupled to the master faces whose reference x-range lies within one slave face length
// of its own; a pairing found later during the run is added by couple_missing_pairs() and the pattern rebuilt.
// Coupling every slave dof with every master dof instead makes a dense block that the direct
// solver has to factor.
void ContactProblem::setup_sparsity() {
  coupled_masters_.assign(slave_faces_.size(), {});
  for (unsigned s = 0; s < slave_faces_.size(); ++s) {
    const auto& S = slave_faces_[s].reference_nodes;
    const double lo = std::min(S[0].x(), S[1].x()), hi = std::max(S[0].x(), S[1].x()), margin = hi - lo;
    for (unsigned m = 0; m < master_faces_.size(); ++m) {
      const auto& M = master_faces_[m].reference_nodes;
      if (std::max(M[0].x(), M[1].x()) >= lo - margin && std::min(M[0].x(), M[1].x()) <= hi + margin)
        coupled_masters_[s].push_back(m);
    }
  }
  build_sparsity();
}

void ContactProblem::build_sparsity() {
  dealii::DynamicSparsityPattern dsp(dof_handler_.n_dofs());
  dealii::DoFTools::make_sparsity_pattern(dof_handler_, dsp, constraints_, false);
  for (unsigned s = 0; s < slave_faces_.size(); ++s)
    for (unsigned m : coupled_masters_[s])
      for (auto a : slave_faces_[s].dofs)
        for (auto b : master_faces_[m].dofs) {
          dsp.add(a, b);
          dsp.add(b, a);
        }
  sparsity_.copy_from(dsp);
  matrix_.reinit(sparsity_);
}

bool ContactProblem::is_coupled(unsigned slave_face, unsigned master_face) const {
  const auto& m = coupled_masters_[slave_face];
  return std::find(m.begin(), m.end(), master_face) != m.end();
}

// Adds the pairings the last assembly found outside the pattern (with the master faces next to
// it in the list, usually its neighbours along the boundary) and rebuilds it; false when none.
bool ContactProblem::couple_missing_pairs() {
  if (missing_couplings_.empty()) return false;
  for (const auto& [s, m] : missing_couplings_)
    for (int d = -1; d <= 1; ++d) {
      const int n = static_cast<int>(m) + d;
      if (n < 0 || n >= static_cast<int>(master_faces_.size())) continue;
      if (!is_coupled(s, static_cast<unsigned>(n))) coupled_masters_[s].push_back(static_cast<unsigned>(n));
    }
  missing_couplings_.clear();
  build_sparsity();
  return true;
}

void ContactProblem::setup_friction() {
  rigid_friction_ = load_friction(scene_.rigid_contact.friction);
  deformable_friction_ = load_friction(scene_.deformable_contact.friction);
}

} // namespace fe_demo::solver
