#include "friction_law/model/form_removal.hpp"

#include "friction_law/model/input_error.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace friction_law::model {
namespace {

// Coordinates are centred and scaled to O(1) before fitting: raw SI values (1e-6 m) would make
// the normal equations of the quadric fits ill-conditioned.
struct Scaling {
  double x0, y0, z0, length;
};

Scaling scaling_of(const HeightMap& map) {
  const double lx = static_cast<double>(map.nx() - 1) * map.dx();
  const double ly = static_cast<double>(map.ny() - 1) * map.dy();
  const double length = std::max({lx, ly, map.dx(), map.dy()});
  return {0.5 * lx, 0.5 * ly, mean_height(map), length};
}

double x_of(const HeightMap& m, std::size_t i, const Scaling& s) {
  return (static_cast<double>(i) * m.dx() - s.x0) / s.length;
}
double y_of(const HeightMap& m, std::size_t j, const Scaling& s) {
  return (static_cast<double>(j) * m.dy() - s.y0) / s.length;
}
double z_of(const HeightMap& m, std::size_t i, std::size_t j, const Scaling& s) { return (m(i, j) - s.z0) / s.length; }

// A circle (2D) or sphere (3D) in scaled coordinates; `up` means the map is the upper cap.
struct Ball {
  Eigen::Vector3d centre; // (xc, yc, zc); unused components zero
  double radius;
  bool up;
};

// Vertical height of the cap above (x, y) in scaled coordinates, or NaN outside the ball.
double cap_height(const Ball& b, double x, double y, bool use_x, bool use_y) {
  const double ddx = use_x ? x - b.centre.x() : 0.0, ddy = use_y ? y - b.centre.y() : 0.0;
  const double r2 = b.radius * b.radius - ddx * ddx - ddy * ddy;
  if (r2 <= 0.0) return std::nan("");
  return b.centre.z() + (b.up ? 1.0 : -1.0) * std::sqrt(r2);
}

// Algebraic (Kåsa) fit: x² + y² + z² + D x + E y + F z + G = 0 is linear in D, E, F, G, and exact
// for points on a sphere. Only the coordinates flagged use_x / use_y enter (cylinder = 2D circle).
Ball algebraic_fit(const HeightMap& m, const Scaling& s, bool use_x, bool use_y) {
  Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
  Eigen::Vector4d atb = Eigen::Vector4d::Zero();
  for (std::size_t j = 0; j < m.ny(); ++j)
    for (std::size_t i = 0; i < m.nx(); ++i) {
      const double x = use_x ? x_of(m, i, s) : 0.0, y = use_y ? y_of(m, j, s) : 0.0, z = z_of(m, i, j, s);
      const Eigen::Vector4d a(x, y, z, 1.0);
      ata += a * a.transpose();
      atb -= a * (x * x + y * y + z * z);
    }
  if (!use_x) ata(0, 0) = 1.0; // the unused coordinate is identically zero: pin its coefficient
  if (!use_y) ata(1, 1) = 1.0;
  const Eigen::Vector4d p = ata.ldlt().solve(atb);
  Ball b;
  b.centre = Eigen::Vector3d(-0.5 * p(0), -0.5 * p(1), -0.5 * p(2));
  const double r2 = b.centre.squaredNorm() - p(3);
  if (!(r2 > 0.0) || !std::isfinite(r2))
    throw NumericalError("form removal: the heights are not close to a sphere or cylinder (algebraic fit failed)");
  b.radius = std::sqrt(r2);
  b.up = b.centre.z() < 0.0; // centre below the mean height: the map is the upper cap
  return b;
}

// Sum of squared vertical residuals; +inf when a point lies outside the ball.
double residual_cost(const HeightMap& m, const Scaling& s, const Ball& b, bool use_x, bool use_y) {
  double cost = 0.0;
  for (std::size_t j = 0; j < m.ny(); ++j)
    for (std::size_t i = 0; i < m.nx(); ++i) {
      const double c = cap_height(b, x_of(m, i, s), y_of(m, j, s), use_x, use_y);
      if (std::isnan(c)) return INFINITY;
      const double r = z_of(m, i, j, s) - c;
      cost += r * r;
    }
  return cost;
}

// Gauss–Newton with step halving on the vertical residuals (the least-squares criterion of a
// profilometer's form removal). Parameters: the used centre coordinates, zc and radius.
Ball refine(const HeightMap& m, const Scaling& s, Ball b, bool use_x, bool use_y) {
  double cost = residual_cost(m, s, b, use_x, use_y);
  for (int iteration = 0; iteration < 30 && std::isfinite(cost); ++iteration) {
    Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
    Eigen::Vector4d jtr = Eigen::Vector4d::Zero();
    const double sign = b.up ? 1.0 : -1.0;
    for (std::size_t j = 0; j < m.ny(); ++j)
      for (std::size_t i = 0; i < m.nx(); ++i) {
        const double x = x_of(m, i, s), y = y_of(m, j, s);
        const double ddx = use_x ? x - b.centre.x() : 0.0, ddy = use_y ? y - b.centre.y() : 0.0;
        const double root = std::sqrt(b.radius * b.radius - ddx * ddx - ddy * ddy);
        const double r = z_of(m, i, j, s) - (b.centre.z() + sign * root);
        // d(cap)/d(xc, yc, zc, R)
        const Eigen::Vector4d g(sign * ddx / root, sign * ddy / root, 1.0, sign * b.radius / root);
        jtj += g * g.transpose();
        jtr += g * r;
      }
    if (!use_x) jtj(0, 0) = 1.0;
    if (!use_y) jtj(1, 1) = 1.0;
    const Eigen::Vector4d step = jtj.ldlt().solve(jtr);
    Ball trial = b;
    double trial_cost = INFINITY;
    for (double t = 1.0; t > 1e-4 && !(trial_cost < cost); t *= 0.5) {
      trial = b;
      trial.centre += t * step.head<3>();
      trial.radius += t * step(3);
      trial_cost = trial.radius > 0.0 ? residual_cost(m, s, trial, use_x, use_y) : INFINITY;
    }
    if (!(trial_cost < cost)) break; // no descent left: converged (or exact data, cost 0)
    const bool converged = cost - trial_cost <= 1e-14 * cost;
    b = trial;
    cost = trial_cost;
    if (converged) break;
  }
  return b;
}

HeightMap subtract_ball(const HeightMap& map, bool use_x, bool use_y, const std::string& name) {
  if (map.size() < 5)
    throw InputError("number of points", static_cast<double>(map.size()), ">= 5 for a " + name + " fit");
  const Scaling s = scaling_of(map);
  const Ball b = refine(map, s, algebraic_fit(map, s, use_x, use_y), use_x, use_y);
  HeightMap out = map;
  for (std::size_t j = 0; j < map.ny(); ++j)
    for (std::size_t i = 0; i < map.nx(); ++i) {
      const double c = cap_height(b, x_of(map, i, s), y_of(map, j, s), use_x, use_y);
      if (std::isnan(c)) throw NumericalError("form removal: fitted " + name + " does not cover the whole map");
      out(i, j) = map(i, j) - (s.z0 + s.length * c);
    }
  out.set_metadata("form", name);
  out.set_metadata("form_radius", b.radius * s.length);
  return out;
}

} // namespace

HeightMap remove_plane(const HeightMap& map) {
  const Scaling s = scaling_of(map);
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < map.ny(); ++j)
    for (std::size_t i = 0; i < map.nx(); ++i) {
      const Eigen::Vector3d a(1.0, x_of(map, i, s), y_of(map, j, s));
      ata += a * a.transpose();
      atb += a * z_of(map, i, j, s);
    }
  // A single row or column leaves one slope undetermined: pin it to zero rather than fail.
  if (map.nx() == 1) ata(1, 1) = 1.0;
  if (map.ny() == 1) ata(2, 2) = 1.0;
  const Eigen::Vector3d p = ata.ldlt().solve(atb);
  HeightMap out = map;
  for (std::size_t j = 0; j < map.ny(); ++j)
    for (std::size_t i = 0; i < map.nx(); ++i)
      out(i, j) = map(i, j) - (s.z0 + s.length * (p(0) + p(1) * x_of(map, i, s) + p(2) * y_of(map, j, s)));
  out.set_metadata("form", "plane");
  return out;
}

HeightMap remove_cylinder(const HeightMap& map, CylinderAxis axis) {
  // Axis along x: the cross-section lies in the (y, z) plane.
  return axis == CylinderAxis::x ? subtract_ball(map, false, true, "cylinder-x")
                                 : subtract_ball(map, true, false, "cylinder-y");
}

HeightMap remove_sphere(const HeightMap& map) { return subtract_ball(map, true, true, "sphere"); }

} // namespace friction_law::model
