#pragma once
// The geometry and state of the contact pairs' Gauss points (contact_pairs.hpp): a boundary face
// with its quadratic nodes, a Gauss point on it with its committed and trial state, and a pair's
// friction law as loaded through the C API.
#include "fe_demo/contact/contact_point_state.hpp"
#include "fe_demo/contact/friction.hpp"
#include "fe_demo/contact/law_loader.hpp"

#include <deal.II/dofs/dof_handler.h>

#include <Eigen/Core>

#include <vector>

namespace fe_demo::solver {

// A frictional contact pair's law, loaded once through the C API.
struct PairFriction {
  contact::LawHandle law; // null: frictionless
  contact::FrictionSettings settings;
};

// One Gauss point on a contact face: where it is and what it remembers between steps.
struct ContactPoint {
  unsigned face = 0;           // index into the pair's face list
  unsigned q = 0;              // Gauss point on that face
  double weight = 0.0;         // reference length * Gauss weight [m]
  double current_weight = 0.0; // the current length it stands for [m] (strip-pad pair; the rigid pair: weight)
  double element_size = 0.0;   // reference length of the face [m]
  bool frictional = true;
  contact::ContactPointState committed, trial;
  Eigen::Vector2d x_start = Eigen::Vector2d::Zero(); // position at the last converged step (rigid pair) [m]
  // Last evaluation, for reporting.
  Eigen::Vector2d position = Eigen::Vector2d::Zero(), reference_position = Eigen::Vector2d::Zero();
  double gap = 0.0, pressure = 0.0, traction = 0.0, mu = 0.0;
  int law_status = 0;
  bool active = false;
  bool held_closed = false; // its activity while the solver holds the contact set
  bool has_partner = false; // the last evaluation found a surface to measure the gap to
};

// A boundary face with its 3 (degree 2) nodes ordered start, end, mid so that the outward normal
// is the left normal of start -> end; dofs[2*node + component].
struct ContactFace {
  dealii::TriaActiveIterator<dealii::DoFCellAccessor<2, 2, false>> cell;
  unsigned face_no = 0;
  std::vector<dealii::types::global_dof_index> dofs; // 2 per node
  std::vector<Eigen::Vector2d> reference_nodes;
  double arc_offset = 0.0; // reference arc length of the master boundary at the face start
};

} // namespace fe_demo::solver
