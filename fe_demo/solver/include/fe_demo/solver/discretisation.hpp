#pragma once
// The finite-element discretisation of a scene: the mesh as read and refined (strip material 1,
// pad material 2; mesh.hpp), FE_Q(degree)^2, the cell and contact-face Gauss rules, and the
// reference position of every dof's node. It owns subsection "Discretisation" of the scene.
#include "fe_demo/solver/contact_point.hpp"
#include "fe_demo/solver/discretisation_parameters.hpp"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace fe_demo::solver {

class Discretisation {
public:
  // Reads and checks the mesh (mesh.hpp) and distributes the dofs. Throws SceneError.
  Discretisation(const std::string& mesh_file, const DiscretisationParameters& parameters);
  ~Discretisation();
  Discretisation(const Discretisation&) = delete;
  Discretisation& operator=(const Discretisation&) = delete;

  const DiscretisationParameters& parameters() const { return parameters_; }
  const dealii::Triangulation<2>& triangulation() const { return tria_; }
  const dealii::FESystem<2>& fe() const { return fe_; }
  const dealii::DoFHandler<2>& dof_handler() const { return dof_handler_; }
  const dealii::QGauss<2>& cell_quadrature() const { return cell_quadrature_; }
  const dealii::QGauss<1>& face_quadrature() const { return face_quadrature_; }
  // Reference position of the node that carries `dof`.
  const dealii::Point<2>& support_point(dealii::types::global_dof_index dof) const { return support_points_[dof]; }

  bool has_strip() const { return has_strip_; }
  // The boundary faces with these ids, nodes ordered for an outward left normal (ContactFace).
  std::vector<ContactFace> faces_on(const std::vector<unsigned>& boundary_ids) const;
  // Mid-surface nodes of the strip in the configuration u, ordered along the strip, and the
  // reference height of that mid-surface [m].
  std::vector<Eigen::Vector2d> strip_midline(const dealii::Vector<double>& u) const;
  double strip_mid_y() const { return 0.5 * (strip_bottom_y_ + strip_top_y_); }

private:
  DiscretisationParameters parameters_;
  dealii::Triangulation<2> tria_;
  dealii::FESystem<2> fe_;
  dealii::DoFHandler<2> dof_handler_;
  dealii::QGauss<2> cell_quadrature_;
  dealii::QGauss<1> face_quadrature_;
  std::vector<dealii::Point<2>> support_points_;
  bool has_strip_ = false;
  double strip_bottom_y_ = 1e300, strip_top_y_ = -1e300; // reference faces of the strip [m]
};

} // namespace fe_demo::solver
