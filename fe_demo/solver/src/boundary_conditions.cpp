// Dirichlet dofs of the scene's boundaries, and the holds of the release.
#include "fe_demo/solver/boundary_conditions.hpp"

#include "fe_demo/solver/mesh.hpp"
#include "fe_demo/solver/scene_error.hpp"

#include <deal.II/base/function.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace fe_demo::solver {

BoundaryConditions::BoundaryConditions(const Discretisation& discretisation, const BoundaryParameters& parameters)
    : discretisation_(discretisation) {
  const dealii::FEValuesExtractors::Scalar ux(0), uy(1);
  auto collect = [&](const std::vector<unsigned>& ids, const dealii::FEValuesExtractors::Scalar& comp, unsigned kind) {
    for (unsigned id : ids) {
      std::map<dealii::types::global_dof_index, double> values;
      dealii::VectorTools::interpolate_boundary_values(
          discretisation.dof_handler(), static_cast<dealii::types::boundary_id>(id),
          dealii::Functions::ZeroFunction<2>(2), values, discretisation.fe().component_mask(comp));
      if (values.empty()) throw SceneError("Boundary: boundary id " + std::to_string(id) + " is not in the mesh");
      // kind 0: fixed, 1 + c: driven in component c; drive wins over fix.
      for (const auto& [dof, v] : values) fixed_dofs_[dof] = std::max(fixed_dofs_[dof], kind);
    }
  };
  collect(parameters.fix_x, ux, 0);
  collect(parameters.fix_y, uy, 0);
  collect(parameters.drive_x, ux, 1);
  collect(parameters.drive_y, uy, 2);
  constraints_.clear();
  for (const auto& [dof, kind] : fixed_dofs_) constraints_.add_line(dof);
  constraints_.close();
}

void BoundaryConditions::apply(dealii::Vector<double>& u, const LoadState& load) const {
  for (const auto& [dof, kind] : fixed_dofs_) u(dof) = kind == 0 ? 0.0 : load.boundary_displacement(kind - 1);
}

Eigen::Vector2d BoundaryConditions::drive_force(const dealii::Vector<double>& internal_force) const {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  for (const auto& [dof, kind] : fixed_dofs_)
    if (kind > 0) force(kind - 1) += internal_force(dof);
  return force;
}

void BoundaryConditions::hold_pad_and_pin_strip() {
  const auto& fe = discretisation_.fe();
  std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
  dealii::types::global_dof_index pin = dealii::numbers::invalid_dof_index;
  double best = 1e300;
  const double y_mid = discretisation_.strip_mid_y();
  for (const auto& cell : discretisation_.dof_handler().active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    for (unsigned i = 0; i < dofs.size(); ++i) {
      if (cell->material_id() == pad_material) {
        if (!constraints_.is_constrained(dofs[i])) constraints_.add_line(dofs[i]); // dofs shared by cells come once
        continue;
      }
      const auto& X = discretisation_.support_point(dofs[i]);
      const double d = std::abs(X[0]) + std::abs(X[1] - y_mid);
      if (fe.system_to_component_index(i).first == 1 && d < best) {
        best = d;
        pin = dofs[i];
      }
    }
  }
  if (!constraints_.is_constrained(pin)) constraints_.add_line(pin);
  constraints_.close();
}

} // namespace fe_demo::solver
