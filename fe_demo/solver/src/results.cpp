// What a run leaves behind in its output directory: VTU/PVD fields for ParaView, the step
// history, contact-point tables, the strip mid-line profiles and run.json. Every file is written
// to a temporary name and renamed, so an interrupted run never leaves a half-written file.
#include "fe_demo/solver/mesh.hpp"
#include "fe_demo/solver/problem.hpp"

#include <deal.II/numerics/data_out.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

namespace fe_demo::solver {
namespace {

// A failed write (a full disk) removes the temporary file, so the directory holds only whole files;
// the previous file of that name, if any, stays.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& body) {
  const std::string tmp = path + ".tmp";
  bool written = false;
  {
    std::ofstream out(tmp);
    if (!out) throw OutputError("cannot create '" + tmp + "'");
    out.precision(12);
    try {
      body(out); // deal.II's VTU writer throws ExcIO when the stream fails
      out.flush();
      written = static_cast<bool>(out);
    } catch (const std::exception&) {
      written = false;
    }
  }
  std::error_code ec;
  if (written) std::filesystem::rename(tmp, path, ec);
  if (!written || ec) {
    std::filesystem::remove(tmp, ec);
    throw OutputError("writing '" + path + "' failed (disk full or no permission?)");
  }
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) && v > 0 ? nlohmann::json(v) : nlohmann::json(); }

void write_profile(const std::string& path, const std::vector<Eigen::Vector2d>& midline) {
  write_atomically(path, [&](std::ostream& out) {
    out << "x,y\n";
    for (const auto& p : midline) out << p.x() << ',' << p.y() << '\n';
  });
}

} // namespace

void ContactProblem::write_vtu(const std::string& label) {
  dealii::DataOut<2> out;
  out.attach_dof_handler(dof_handler_);
  const std::vector<std::string> names(2, "displacement");
  const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> kinds(
      2, dealii::DataComponentInterpretation::component_is_part_of_vector);
  out.add_data_vector(solution_, names, dealii::DataOut<2>::type_dof_data, kinds);
  dealii::Vector<float> material(tria_.n_active_cells()), plastic(tria_.n_active_cells());
  for (const auto& cell : tria_.active_cell_iterators()) {
    const unsigned c = cell->active_cell_index();
    material(c) = static_cast<float>(cell->material_id());
    for (const auto& st : j2_committed_[c])
      plastic(c) += static_cast<float>(st.accumulated_plastic_strain / j2_committed_[c].size());
  }
  out.add_data_vector(material, "material_id");
  out.add_data_vector(plastic, "plastic_strain");
  out.build_patches(scene_.discretisation.degree);
  const std::string file = "vtu/" + label + ".vtu";
  write_atomically(scene_.output_directory + "/" + file, [&](std::ostream& o) { out.write_vtu(o); });
  vtu_records_.emplace_back(static_cast<double>(vtu_records_.size()), file);
  write_atomically(scene_.output_directory + "/" + scene_.name + ".pvd",
                   [&](std::ostream& o) { dealii::DataOutBase::write_pvd_record(o, vtu_records_); });
}

void ContactProblem::write_history() const {
  write_atomically(scene_.output_directory + "/history.csv", [&](std::ostream& out) {
    out << "step,stage,time,tool_ux,tool_uy,boundary_ux,boundary_uy,release_fraction,tool_force_x,tool_force_y,"
           "drive_force_x,drive_force_y,newton_iterations,max_penetration_ratio,p_max,active_points,sliding_points\n";
    for (const auto& s : history_)
      out << s.step << ',' << s.stage << ',' << s.time << ',' << s.load.tool_displacement.x() << ','
          << s.load.tool_displacement.y() << ',' << s.load.boundary_displacement.x() << ','
          << s.load.boundary_displacement.y() << ',' << (s.load.releasing ? s.load.release_fraction : 1.0) << ','
          << s.tool_force.x() << ',' << s.tool_force.y() << ',' << s.drive_force.x() << ',' << s.drive_force.y() << ','
          << s.iterations << ',' << s.max_penetration_ratio << ',' << s.p_max << ',' << s.active_points << ','
          << s.sliding_points << '\n';
  });
}

void ContactProblem::write_contact_points(const std::string& label) const {
  write_atomically(scene_.output_directory + "/contact_" + label + ".csv", [&](std::ostream& out) {
    out << "pair,X,Y,x,y,gap,pressure,traction,mu,active,sliding,elastic_slip,law_status,element_size\n";
    auto rows = [&](const std::vector<ContactPoint>& points, const char* pair) {
      for (const auto& p : points)
        out << pair << ',' << p.reference_position.x() << ',' << p.reference_position.y() << ',' << p.position.x()
            << ',' << p.position.y() << ',' << p.gap << ',' << p.pressure << ',' << p.traction << ',' << p.mu << ','
            << p.active << ',' << p.committed.slip.sliding << ',' << p.committed.slip.elastic_slip[0] << ','
            << p.law_status << ',' << p.element_size << '\n';
    };
    rows(rigid_points_, "rigid");
    rows(slave_points_, "deformable");
  });
}

// Mid-surface nodes of the strip in the current configuration, ordered along the strip.
std::vector<Eigen::Vector2d> ContactProblem::strip_midline() const {
  const double y_mid = 0.5 * (strip_bottom_y_ + strip_top_y_);
  const double tol = 1e-6 * std::max(1e-12, strip_top_y_ - strip_bottom_y_);
  std::map<double, Eigen::Vector2d> by_x; // reference x -> current position
  std::vector<dealii::types::global_dof_index> dofs(fe_.n_dofs_per_cell());
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (cell->material_id() != strip_material) continue;
    cell->get_dof_indices(dofs);
    for (unsigned i = 0; i < dofs.size(); ++i) {
      const auto& X = support_points_[dofs[i]];
      if (std::abs(X[1] - y_mid) > tol) continue;
      const unsigned c = fe_.system_to_component_index(i).first;
      auto& p = by_x.try_emplace(X[0], Eigen::Vector2d(X[0], X[1])).first->second;
      p(c) = X[c] + solution_(dofs[i]);
    }
  }
  std::vector<Eigen::Vector2d> line;
  for (const auto& [x, p] : by_x) line.push_back(p);
  return line;
}

void ContactProblem::write_run_summary(bool completed, double wall_time, const std::string& message) const {
  const auto& loaded = springback_.loaded_midline();
  const auto& released = springback_.released_midline();
  if (!loaded.empty()) write_profile(scene_.output_directory + "/profile_loaded.csv", loaded);
  if (!released.empty()) write_profile(scene_.output_directory + "/profile_springback.csv", released);
  // Points outside the box of the law under comparison: the strip-pad pair's when there is one.
  unsigned out_of_range = 0;
  const std::size_t first = slave_points_.empty() ? 0 : rigid_points_.size();
  for (std::size_t i = first; i < point_was_out_of_range_.size(); ++i)
    out_of_range += point_was_out_of_range_[i] ? 1 : 0;
  // Penetration while the tools load the strip: during the release the softened contacts are
  // meant to let the strip sink into the frozen tools.
  double max_pen = 0.0;
  for (const auto& s : history_)
    if (!s.load.releasing) max_pen = std::max(max_pen, s.max_penetration_ratio);
  nlohmann::json j;
  j["name"] = scene_.name;
  j["completed"] = completed;
  j["message"] = message;
  const measure::FormedArc& arc = springback_.loaded_arc();
  j["R_f_loaded"] = number_or_null(arc.radius);
  j["R_f_springback"] = number_or_null(springback_.radius());
  // After springback the curvature along the formed arc is no longer constant; the radius over
  // an arc selected afresh on it is kept for comparison (docs/fe-demo-measure.md).
  j["R_f_springback_reselected_arc"] = number_or_null(springback_.reselected_radius());
  if (arc.found) j["R_f_arc"] = {{"first_node", arc.first}, {"last_node", arc.last}, {"angle", arc.angle}};
  j["p_max"] = loaded_summary_.p_max;
  j["p_mean"] = loaded_p_mean_;
  j["mu_mean"] = loaded_mu_mean_;
  j["out_of_range"] = out_of_range;
  j["newton_iterations"] = total_iterations_;
  j["steps_accepted_at_stall_tolerance"] = stalled_steps_;
  j["steps_converged_as_last_resort"] = last_resort_steps_;
  j["worst_accepted_relative_residual"] = worst_accepted_residual_;
  j["wall_time"] = wall_time;
  j["steps"] = step_count_;
  j["max_penetration_ratio"] = max_pen;
  j["dofs"] = dof_handler_.n_dofs();
  j["cells"] = tria_.n_active_cells();
  j["deformable_law"] = scene_.deformable_contact.friction.law_file;
  j["limiting_displacement"] = scene_.deformable_contact.friction.limiting_displacement;
  j["rigid_law"] = scene_.rigid_contact.friction.law_file;
  if (!scene_.parameters_json.empty()) j["scene"] = nlohmann::json::parse(scene_.parameters_json);
  j["units"] = {{"R_f", "m"}, {"p", "Pa"}, {"wall_time", "s"}, {"angle", "rad"}};
  write_atomically(scene_.output_directory + "/run.json", [&](std::ostream& out) { out << j.dump(2) << '\n'; });
}

} // namespace fe_demo::solver
