#pragma once
// The two deformable bodies (subsections "Strip" and "Pad"): a J2-plastic strip (material id 1)
// and a neo-Hookean pad (material id 2), total Lagrangian in plane strain, with the strip's
// Gauss-point history (committed at a converged step, trial during Newton). Their internal
// forces and tangent go into the global system. docs/fe-demo-materials.md gives the models.
#include "fe_demo/materials/j2_plasticity.hpp"
#include "fe_demo/materials/neo_hookean.hpp"
#include "fe_demo/solver/body_parameters.hpp"
#include "fe_demo/solver/discretisation.hpp"
#include "fe_demo/solver/global_system.hpp"

#include <deal.II/fe/fe_values.h>

#include <vector>

namespace fe_demo::solver {

class Bodies {
public:
  // Throws friction_law::InputError for material parameters outside their ranges.
  Bodies(const Discretisation& discretisation, const StripParameters& strip, const PadParameters& pad);

  // Internal forces (and the tangent) at u into `system`; the strip's trial history follows u.
  // Throws friction_law::NumericalError naming the cell for an inverted element.
  void assemble(const dealii::Vector<double>& u, GlobalSystem& system, bool with_matrix);
  // The converged step's trial history becomes the committed one.
  void commit() { j2_committed_ = j2_trial_; }
  // The committed history at the Gauss points of a cell (empty for a pad cell).
  const std::vector<materials::J2State>& committed_history(unsigned cell_index) const {
    return j2_committed_[cell_index];
  }

private:
  void assemble_strip_cell(const dealii::FEValues<2>& fev, unsigned cell_index, const std::vector<double>& u_local,
                           dealii::FullMatrix<double>& k, dealii::Vector<double>& r, bool with_matrix);
  void assemble_pad_cell(const dealii::FEValues<2>& fev, const std::vector<double>& u_local,
                         dealii::FullMatrix<double>& k, dealii::Vector<double>& r, bool with_matrix) const;

  const Discretisation& discretisation_;
  materials::J2Parameters strip_;
  materials::NeoHookeanParameters pad_;
  bool mean_dilatation_;
  std::vector<std::vector<materials::J2State>> j2_committed_, j2_trial_; // [cell][q]
};

} // namespace fe_demo::solver
