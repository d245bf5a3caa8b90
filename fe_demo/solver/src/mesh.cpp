// Mesh input and the check that bodies share no vertex.
#include "fe_demo/solver/mesh.hpp"

#include "fe_demo/solver/scene.hpp"

#include <deal.II/grid/grid_in.h>

#include <fstream>
#include <map>
#include <sstream>

namespace fe_demo::solver {

void read_mesh(const std::string& path, unsigned refinements, dealii::Triangulation<2>& tria) {
  std::ifstream in(path);
  if (!in) throw SceneError("mesh: file '" + path + "' cannot be opened");
  dealii::GridIn<2> grid_in;
  grid_in.attach_triangulation(tria);
  try {
    grid_in.read_msh(in);
  } catch (const dealii::ExceptionBase& e) {
    std::ostringstream msg;
    e.print_info(msg);
    throw SceneError("mesh: file '" + path + "' cannot be read: " + msg.str());
  }
  for (const auto& cell : tria.active_cell_iterators())
    if (cell->material_id() != strip_material && cell->material_id() != pad_material)
      throw SceneError("mesh: file '" + path + "' has a cell of material id " + std::to_string(cell->material_id()) +
                       "; valid ids are 1 (strip) and 2 (pad)");
  check_no_shared_vertices(tria);
  check_cell_shapes(tria, path);
  tria.refine_global(refinements);
}

void check_cell_shapes(const dealii::Triangulation<2>& tria, const std::string& path) {
  // deal.II numbers a quadrilateral's vertices lexicographically; counter-clockwise they are 0 1 3 2.
  static constexpr unsigned ring[4] = {0, 1, 3, 2};
  for (const auto& cell : tria.active_cell_iterators()) {
    if (cell->n_vertices() != 4) continue;
    const double size = cell->diameter();
    for (unsigned k = 0; k < 4; ++k) {
      const auto here = cell->vertex(ring[k]), next = cell->vertex(ring[(k + 1) % 4]),
                 prev = cell->vertex(ring[(k + 3) % 4]);
      const auto a = next - here, b = prev - here;
      const double jacobian = a[0] * b[1] - a[1] * b[0]; // > 0 at a convex, counter-clockwise corner
      if (!(jacobian > 1e-12 * size * size)) {
        std::ostringstream msg;
        msg << "mesh: file '" << path << "' has an inverted or degenerate cell (material id " << cell->material_id()
            << ", corner at (" << here << "), corner Jacobian " << jacobian << " m^2); every quadrilateral must be "
            << "convex with its corners counter-clockwise";
        throw SceneError(msg.str());
      }
    }
  }
}

void check_no_shared_vertices(const dealii::Triangulation<2>& tria) {
  std::map<unsigned, unsigned> owner; // vertex index -> material id of the first cell using it
  for (const auto& cell : tria.active_cell_iterators())
    for (unsigned v = 0; v < cell->n_vertices(); ++v) {
      const auto [it, inserted] = owner.emplace(cell->vertex_index(v), cell->material_id());
      if (!inserted && it->second != cell->material_id()) {
        std::ostringstream msg;
        msg << "mesh: vertex at (" << cell->vertex(v) << ") is shared by material ids " << it->second << " and "
            << cell->material_id() << "; bodies must be meshed without common nodes";
        throw SceneError(msg.str());
      }
    }
}

} // namespace fe_demo::solver
