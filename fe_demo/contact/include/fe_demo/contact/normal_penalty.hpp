#pragma once
// The normal law of a penalty contact point: its pressure p(g) once it is closed (g <= 0, or held
// closed by the solver, contact_activity.hpp).
//
// Plain penalty (smoothing s = 0): p = -epsilon g. Its stiffness jumps from 0 to epsilon at
// g = 0, so a point at the edge of the contact zone can switch between the two from one Newton
// iteration to the next, and the iteration cycles.
// Smoothed penalty (s > 0, a penetration [m]): a C1 quadratic over the first s of penetration,
//   p = epsilon g^2 / (2 s)          for -s < g <= 0,
//   p = -epsilon (g + s/2)           for g <= -s,
// so that p and dp/dg are continuous where a point closes; a closed point carries epsilon s/2
// less than the plain penalty would, i.e. it penetrates s/2 more at the same pressure.
// Held closed at g > 0: p = -epsilon g (tensile), so that Newton keeps a stiffness while the
// solver decides whether the point should open.
namespace fe_demo::contact {

struct NormalPenalty {
  double penalty = 0.0;   // epsilon_N [Pa/m], > 0
  double smoothing = 0.0; // s [m], >= 0; 0: the plain penalty
};

// p(g) of a closed point; S a double or a dual number.
template <class S> S normal_pressure(const S& gap, const NormalPenalty& law) {
  if (law.smoothing == 0.0 || gap > 0.0) return -law.penalty * gap;
  if (gap <= -law.smoothing) return -law.penalty * (gap + 0.5 * law.smoothing);
  return law.penalty / (2.0 * law.smoothing) * (gap * gap);
}

} // namespace fe_demo::contact
