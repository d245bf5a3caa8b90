#pragma once
// The Dirichlet conditions of a scene (subsection "Boundary"): "fix" boundaries stay at zero,
// "drive" boundaries follow the load programme. Newton works on increments, so every such dof is
// a homogeneous constraint of the linear systems; the prescribed values go into the iterate.
#include "fe_demo/solver/boundary_parameters.hpp"
#include "fe_demo/solver/discretisation.hpp"
#include "fe_demo/solver/load_state.hpp"

#include <deal.II/lac/affine_constraints.h>

#include <map>

namespace fe_demo::solver {

class BoundaryConditions {
public:
  // Throws SceneError for a boundary id that is not in the mesh.
  BoundaryConditions(const Discretisation& discretisation, const BoundaryParameters& parameters);

  const dealii::AffineConstraints<double>& constraints() const { return constraints_; }
  // Sets the prescribed dofs of u to their values at `load`.
  void apply(dealii::Vector<double>& u, const LoadState& load) const;
  // The reaction of the drive boundaries: the internal forces at their dofs [N/m].
  Eigen::Vector2d drive_force(const dealii::Vector<double>& internal_force) const;
  // For springback: every pad dof held, and the strip's vertical rigid motion held at one
  // mid-line node on the symmetry axis.
  void hold_pad_and_pin_strip();

private:
  const Discretisation& discretisation_;
  std::map<dealii::types::global_dof_index, unsigned> fixed_dofs_; // dof -> 0 fixed, 1 + c driven in component c
  dealii::AffineConstraints<double> constraints_;
};

} // namespace fe_demo::solver
