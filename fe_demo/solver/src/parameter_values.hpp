#pragma once
// Values of scene keys that ParameterHandler returns as text: lists of boundary ids, (x, y)
// pairs and file names relative to the scene file.
#include <deal.II/base/utilities.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace fe_demo::solver {

inline std::vector<unsigned> id_list(const std::string& text) {
  std::vector<unsigned> ids;
  for (const auto& item : dealii::Utilities::split_string_list(text))
    ids.push_back(static_cast<unsigned>(std::stoul(item)));
  return ids;
}

inline std::array<double, 2> pair_of(const std::string& text) {
  const auto v = dealii::Utilities::string_to_double(dealii::Utilities::split_string_list(text));
  return {v.at(0), v.at(1)};
}

// A file named in a scene, relative to the scene's folder; "" or "none": no file.
inline std::string resolve(const std::filesystem::path& base, const std::string& file) {
  if (file.empty() || file == "none") return "";
  const std::filesystem::path p(file);
  return (p.is_absolute() ? p : base / p).lexically_normal().string();
}

} // namespace fe_demo::solver
