#pragma once
// Reading a scene's gmsh mesh and the start-up checks on it (meshes/README.md for the ids).
#include <deal.II/grid/tria.h>

#include <string>

namespace fe_demo::solver {

inline constexpr unsigned strip_material = 1;
inline constexpr unsigned pad_material = 2;

// Reads an ASCII MSH file through GridIn::read_msh(std::istream&), which keeps the physical ids
// (the file-name overload goes through the gmsh library and was seen to zero them), refines it
// `refinements` times, and checks it. Throws SceneError naming the file.
void read_mesh(const std::string& path, unsigned refinements, dealii::Triangulation<2>& tria);

// Bodies must be meshed separately: a vertex used by cells of two material ids would glue them.
// Throws SceneError with the vertex position when one is found.
void check_no_shared_vertices(const dealii::Triangulation<2>& tria);

// Every quadrilateral convex with counter-clockwise corners (a positive Jacobian at each corner):
// an inverted or collapsed cell of the mesh file would give a singular or negative volume at the
// first assembly. Throws SceneError naming the file, the material id and the corner.
void check_cell_shapes(const dealii::Triangulation<2>& tria, const std::string& path);

} // namespace fe_demo::solver
