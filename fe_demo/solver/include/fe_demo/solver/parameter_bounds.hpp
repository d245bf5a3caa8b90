#pragma once
// Upper bounds of the scene keys that are open-ended in physics: far beyond any forming scene, but
// small enough that stiffness times displacement stays finite in the assembly.
namespace fe_demo::solver::bounds {

inline constexpr double max_modulus = 1e15; // moduli and stresses [Pa]
inline constexpr double max_penalty = 1e20; // contact penalties [Pa/m]
inline constexpr double max_length = 1e3;   // positions, displacements, radii, smoothing [m]

} // namespace fe_demo::solver::bounds
