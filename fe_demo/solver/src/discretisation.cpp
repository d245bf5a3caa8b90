// The mesh, the finite element and its dofs, and the geometry read off them: contact faces and
// the strip's mid-line.
#include "fe_demo/solver/discretisation.hpp"

#include "fe_demo/solver/mesh.hpp"

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q1.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace fe_demo::solver {
namespace {

bool contains(const std::vector<unsigned>& ids, unsigned id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

} // namespace

Discretisation::Discretisation(const std::string& mesh_file, const DiscretisationParameters& parameters)
    : parameters_(parameters), fe_(dealii::FE_Q<2>(parameters.degree), 2), dof_handler_(tria_),
      cell_quadrature_(parameters.degree + 1), face_quadrature_(parameters.contact_quadrature_points) {
  read_mesh(mesh_file, parameters.refinements, tria_);
  dof_handler_.distribute_dofs(fe_);
  support_points_.resize(dof_handler_.n_dofs());
  dealii::DoFTools::map_dofs_to_support_points(dealii::MappingQ1<2>(), dof_handler_, support_points_);
  for (const auto& cell : tria_.active_cell_iterators())
    if (cell->material_id() == strip_material) {
      has_strip_ = true;
      for (unsigned v = 0; v < cell->n_vertices(); ++v) {
        strip_bottom_y_ = std::min(strip_bottom_y_, cell->vertex(v)[1]);
        strip_top_y_ = std::max(strip_top_y_, cell->vertex(v)[1]);
      }
    }
}

Discretisation::~Discretisation() { dof_handler_.clear(); }

std::vector<ContactFace> Discretisation::faces_on(const std::vector<unsigned>& boundary_ids) const {
  std::vector<ContactFace> faces;
  std::vector<dealii::types::global_dof_index> face_dofs(fe_.n_dofs_per_face());
  for (const auto& cell : dof_handler_.active_cell_iterators())
    for (unsigned f = 0; f < cell->n_faces(); ++f) {
      if (!cell->face(f)->at_boundary() || !contains(boundary_ids, cell->face(f)->boundary_id())) continue;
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

std::vector<Eigen::Vector2d> Discretisation::strip_midline(const dealii::Vector<double>& u) const {
  const double y_mid = strip_mid_y();
  const double tol = 1e-6 * std::max(1e-12, strip_top_y_ - strip_bottom_y_);
  std::map<double, Eigen::Vector2d> by_x; // reference x -> current position
  std::vector<dealii::types::global_dof_index> dofs(fe_.n_dofs_per_cell());
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (cell->material_id() != strip_material) continue;
    cell->get_dof_indices(dofs);
    for (unsigned i = 0; i < dofs.size(); ++i) {
      const auto& X = support_points_[dofs[i]];
      if (std::abs(X[1] - y_mid) > tol) continue;
      const unsigned c = fe_.system_to_component_index(i).first;
      auto& p = by_x.try_emplace(X[0], Eigen::Vector2d(X[0], X[1])).first->second;
      p(c) = X[c] + u(dofs[i]);
    }
  }
  std::vector<Eigen::Vector2d> line;
  for (const auto& [x, p] : by_x) line.push_back(p);
  return line;
}

} // namespace fe_demo::solver
