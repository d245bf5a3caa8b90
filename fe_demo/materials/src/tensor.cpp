#include "fe_demo/materials/tensor.hpp"

#include "friction_law/errors/input_error.hpp"

#include <cmath>

namespace fe_demo::materials {

Matrix3 embed_plane_strain(const Matrix2& F_in_plane) {
  Matrix3 F = Matrix3::Identity();
  F.topLeftCorner<2, 2>() = F_in_plane;
  return F;
}

Matrix2 in_plane(const Matrix3& P) { return P.topLeftCorner<2, 2>(); }

Eigen::Matrix4d in_plane(const Tangent& tangent) {
  Eigen::Matrix4d out;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) out(2 * i + j, 2 * k + l) = tangent(3 * i + j, 3 * k + l);
  return out;
}

Matrix3 unit_direction(int k, int l) {
  Matrix3 d = Matrix3::Zero();
  d(k, l) = 1.0;
  return d;
}

void set_tangent_column(Tangent& tangent, int k, int l, const Matrix3& dP) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) tangent(3 * i + j, 3 * k + l) = dP(i, j);
}

double require_positive_jacobian(const Matrix3& F) {
  const double J = F.determinant();
  if (!(J > 0.0) || !std::isfinite(J))
    throw friction_law::InputError("J = det F", J, "finite and > 0 (element inverted?)");
  return J;
}

} // namespace fe_demo::materials
