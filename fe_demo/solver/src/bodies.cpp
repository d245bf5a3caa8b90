// Internal forces and tangent of the two bodies (total Lagrangian, plane strain).
//   strip: J2 finite-strain plasticity of fe_demo/materials, F embedded in 3D with F33 = 1;
//   pad:   compressible neo-Hookean, Psi = G/2 (tr C - 3) - G ln J + lambda/2 (ln J)^2, with the
//          locking volumetric term lambda/2 (ln J)^2 evaluated on the element mean dilatation
//          Jbar = (1/V0) int J dV0 (a Q2-P0 mean-dilatation element: inf-sup stable, no locking
//          as nu -> 0.5). The -G ln J term is of order G and is kept pointwise.
#include "fe_demo/solver/bodies.hpp"

#include "fe_demo/materials/tensor.hpp"
#include "fe_demo/solver/mesh.hpp"
#include "friction_law/errors/input_error.hpp"

#include <deal.II/fe/fe_values.h>

#include <cmath>
#include <sstream>

namespace fe_demo::solver {
namespace {

using Eigen::Matrix2d;

// Displacement gradient of the cell at Gauss point q: sum_i u_i e_c(i) (x) grad N_i.
Matrix2d deformation_gradient(const dealii::FEValues<2>& fev, const std::vector<unsigned>& component,
                              const std::vector<double>& u_local, unsigned q) {
  Matrix2d F = Matrix2d::Identity();
  for (unsigned i = 0; i < u_local.size(); ++i) {
    const auto g = fev.shape_grad(i, q);
    F(component[i], 0) += u_local[i] * g[0];
    F(component[i], 1) += u_local[i] * g[1];
  }
  return F;
}

// grad N_i : M for the vector shape function e_c (x) grad N.
double contract(const dealii::Tensor<1, 2>& g, unsigned c, const Matrix2d& M) {
  return M(c, 0) * g[0] + M(c, 1) * g[1];
}

// grad N_i : A : grad N_j with A(2i+j, 2k+l) = dP_ij/dF_kl.
double contract(const dealii::Tensor<1, 2>& gi, unsigned ci, const Eigen::Matrix4d& A, const dealii::Tensor<1, 2>& gj,
                unsigned cj) {
  double s = 0.0;
  for (unsigned l = 0; l < 2; ++l)
    for (unsigned n = 0; n < 2; ++n) s += gi[l] * A(2 * ci + l, 2 * cj + n) * gj[n];
  return s;
}

// d(F^{-T})_ij/dF_kl = -Finv_jk Finv_li, the building block of both pad tangents.
Eigen::Matrix4d inverse_transpose_derivative(const Matrix2d& Finv) {
  Eigen::Matrix4d D;
  for (unsigned i = 0; i < 2; ++i)
    for (unsigned j = 0; j < 2; ++j)
      for (unsigned k = 0; k < 2; ++k)
        for (unsigned l = 0; l < 2; ++l) D(2 * i + j, 2 * k + l) = -Finv(j, k) * Finv(l, i);
  return D;
}

// The pad at one Gauss point: isochoric-plus-(-G ln J) stress and its tangent, and J F^{-T} with
// its derivative (the volumetric part is added per element, where Jbar is known).
struct PadPoint {
  Matrix2d P_dev, JFinvT;
  Eigen::Matrix4d A_dev, A_J;
  double J;
};

PadPoint pad_point(double G, const Matrix2d& F) {
  PadPoint p;
  p.J = F.determinant();
  if (!(p.J > 0.0) || !std::isfinite(p.J))
    throw friction_law::NumericalError("pad: det F = " + std::to_string(p.J) + " <= 0 (inverted element)");
  const Matrix2d Finv = F.inverse();
  const Matrix2d FinvT = Finv.transpose();
  p.P_dev = G * (F - FinvT);
  const Eigen::Matrix4d dFinvT = inverse_transpose_derivative(Finv);
  p.A_dev = G * (Eigen::Matrix4d::Identity() - dFinvT);
  p.JFinvT = p.J * FinvT;
  Eigen::Vector4d vecFinvT; // row-major flattening, like the tangent's index pairs
  for (unsigned i = 0; i < 2; ++i)
    for (unsigned j = 0; j < 2; ++j) vecFinvT(2 * i + j) = FinvT(i, j);
  p.A_J = p.J * (vecFinvT * vecFinvT.transpose() + dFinvT);
  return p;
}

materials::J2Parameters strip_parameters(const StripParameters& s) {
  // An elastic strip (plasticity off) keeps the same code with a yield stress nothing reaches.
  const double yield = s.plasticity ? s.yield_stress : 1e20;
  return {s.youngs_modulus, s.poisson_ratio, {yield, s.plasticity ? s.hardening_saturation : 0.0, s.hardening_rate}};
}

} // namespace

Bodies::Bodies(const Discretisation& discretisation, const StripParameters& strip, const PadParameters& pad)
    : discretisation_(discretisation), strip_(strip_parameters(strip)),
      pad_(materials::NeoHookeanParameters::from_poisson(pad.shear_modulus, pad.poisson_ratio)),
      mean_dilatation_(pad.mean_dilatation) {
  materials::validate(strip_);
  const unsigned nq = discretisation.cell_quadrature().size();
  j2_committed_.assign(discretisation.triangulation().n_active_cells(), {});
  for (const auto& cell : discretisation.dof_handler().active_cell_iterators())
    if (cell->material_id() == strip_material) j2_committed_[cell->active_cell_index()].resize(nq);
  j2_trial_ = j2_committed_;
}

void Bodies::assemble(const dealii::Vector<double>& u, GlobalSystem& system, bool with_matrix) {
  const auto& fe = discretisation_.fe();
  dealii::FEValues<2> fev(fe, discretisation_.cell_quadrature(), dealii::update_gradients | dealii::update_JxW_values);
  const unsigned n = fe.n_dofs_per_cell();
  dealii::FullMatrix<double> k(n, n);
  dealii::Vector<double> r(n);
  std::vector<dealii::types::global_dof_index> dofs(n);
  std::vector<double> u_local(n);
  for (const auto& cell : discretisation_.dof_handler().active_cell_iterators()) {
    fev.reinit(cell);
    k = 0;
    r = 0;
    cell->get_dof_indices(dofs);
    for (unsigned i = 0; i < n; ++i) u_local[i] = u(dofs[i]);
    try {
      if (cell->material_id() == strip_material)
        assemble_strip_cell(fev, cell->active_cell_index(), u_local, k, r, with_matrix);
      else
        assemble_pad_cell(fev, u_local, k, r, with_matrix);
    } catch (const std::exception& e) { // say where, so a failing scene can be diagnosed
      std::ostringstream where;
      where << e.what() << " in the cell at (" << cell->center() << ") of material " << cell->material_id();
      throw friction_law::NumericalError(where.str());
    }
    for (unsigned i = 0; i < n; ++i) system.internal_force()(dofs[i]) += r(i);
    system.add_local(k, r, dofs, with_matrix);
  }
}

void Bodies::assemble_strip_cell(const dealii::FEValues<2>& fev, unsigned cell_index,
                                 const std::vector<double>& u_local, dealii::FullMatrix<double>& k,
                                 dealii::Vector<double>& r, bool with_matrix) {
  const auto& fe = discretisation_.fe();
  const unsigned n = fe.n_dofs_per_cell();
  std::vector<unsigned> comp(n);
  for (unsigned i = 0; i < n; ++i) comp[i] = fe.system_to_component_index(i).first;
  for (unsigned q = 0; q < fev.n_quadrature_points; ++q) {
    const Matrix2d F = deformation_gradient(fev, comp, u_local, q);
    const auto resp = materials::update(strip_, j2_committed_[cell_index][q], materials::embed_plane_strain(F));
    j2_trial_[cell_index][q] = resp.trial;
    const Matrix2d P = materials::in_plane(resp.first_piola);
    const Eigen::Matrix4d A = materials::in_plane(resp.tangent);
    const double w = fev.JxW(q);
    for (unsigned i = 0; i < n; ++i) {
      const auto gi = fev.shape_grad(i, q);
      r(i) += contract(gi, comp[i], P) * w;
      if (!with_matrix) continue;
      for (unsigned j = 0; j < n; ++j) k(i, j) += contract(gi, comp[i], A, fev.shape_grad(j, q), comp[j]) * w;
    }
  }
}

void Bodies::assemble_pad_cell(const dealii::FEValues<2>& fev, const std::vector<double>& u_local,
                               dealii::FullMatrix<double>& k, dealii::Vector<double>& r, bool with_matrix) const {
  const auto& fe = discretisation_.fe();
  const unsigned n = fe.n_dofs_per_cell(), nq = fev.n_quadrature_points;
  std::vector<unsigned> comp(n);
  for (unsigned i = 0; i < n; ++i) comp[i] = fe.system_to_component_index(i).first;
  std::vector<PadPoint> pts;
  double volume = 0.0, J_integral = 0.0;
  for (unsigned q = 0; q < nq; ++q) {
    pts.push_back(pad_point(pad_.shear_modulus, deformation_gradient(fev, comp, u_local, q)));
    volume += fev.JxW(q);
    J_integral += pts.back().J * fev.JxW(q);
  }
  const double lambda = pad_.lame_lambda;
  // Volumetric energy U(J) = lambda/2 (ln J)^2: U' = lambda ln J / J, U'' = lambda (1 - ln J) / J^2.
  auto dU = [lambda](double J) { return lambda * std::log(J) / J; };
  auto d2U = [lambda](double J) { return lambda * (1.0 - std::log(J)) / (J * J); };
  const double Jbar = J_integral / volume;
  // G_i = int J F^{-T} : grad N_i dV0 = V0 dJbar/du_i.
  std::vector<double> Gi(n, 0.0);
  for (unsigned q = 0; q < nq; ++q) {
    const PadPoint& p = pts[q];
    const double w = fev.JxW(q);
    const double pressure = mean_dilatation_ ? dU(Jbar) : dU(p.J);
    const Matrix2d P = p.P_dev + pressure * p.JFinvT;
    const Eigen::Matrix4d A = p.A_dev + pressure * p.A_J;
    std::vector<double> g_q(n);
    for (unsigned i = 0; i < n; ++i) {
      const auto gi = fev.shape_grad(i, q);
      r(i) += contract(gi, comp[i], P) * w;
      g_q[i] = contract(gi, comp[i], p.JFinvT) * w;
      Gi[i] += g_q[i];
    }
    if (!with_matrix) continue;
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j) {
        k(i, j) += contract(fev.shape_grad(i, q), comp[i], A, fev.shape_grad(j, q), comp[j]) * w;
        if (!mean_dilatation_) k(i, j) += d2U(p.J) * g_q[i] * g_q[j] / w;
      }
  }
  if (with_matrix && mean_dilatation_)
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j) k(i, j) += d2U(Jbar) * Gi[i] * Gi[j] / volume;
}

} // namespace fe_demo::solver
