#pragma once
// The discrete equilibrium of a load step, R(u) = f_int(u) - f_contact(u) = 0 with the Dirichlet
// conditions: what Newton iterates on. It assembles the bodies and the contact pairs into one
// global system and widens the sparsity pattern when a new slave-master pairing appears.
#include "fe_demo/solver/bodies.hpp"
#include "fe_demo/solver/boundary_conditions.hpp"
#include "fe_demo/solver/contact_pairs.hpp"
#include "fe_demo/solver/discretisation.hpp"
#include "fe_demo/solver/global_system.hpp"

namespace fe_demo::solver {

class Equilibrium {
public:
  Equilibrium(const Discretisation& discretisation, const BoundaryConditions& boundary, Bodies& bodies,
              ContactPairs& contacts);

  // Residual (and tangent) at u and `load`; the bodies' and contact points' trial states follow u.
  void assemble(const dealii::Vector<double>& u, const LoadState& load, bool with_matrix);
  const GlobalSystem& system() const { return system_; }
  const BoundaryConditions& boundary() const { return boundary_; }
  ContactPairs& contacts() { return contacts_; }
  const ContactPairs& contacts() const { return contacts_; }

private:
  void build_sparsity();

  const Discretisation& discretisation_;
  const BoundaryConditions& boundary_;
  Bodies& bodies_;
  ContactPairs& contacts_;
  GlobalSystem system_;
  bool verbose_; // assembly times on stderr (FE_DEMO_VERBOSE)
};

} // namespace fe_demo::solver
