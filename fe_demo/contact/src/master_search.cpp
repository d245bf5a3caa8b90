#include "fe_demo/contact/master_search.hpp"

#include "friction_law/errors/input_error.hpp"
#include "quadratic_segment.hpp"

#include <cmath>
#include <optional>

namespace fe_demo::contact {
namespace {

// Rounding of the projection at a node shared by two segments may put xi just outside the
// segment on both sides; this tolerance keeps the point on one of them.
constexpr double end_tolerance = 1e-9;

std::optional<MasterSegmentHit> hit_on(const NodeTriple& segment, const Vec2<double>& x, int index) {
  const SegmentNodes<double> nodes{to_vec2(segment[0]), to_vec2(segment[1]), to_vec2(segment[2])};
  const std::optional<double> xi = project_onto_segment(nodes, x, chord_guess(nodes, x));
  if (!xi || *xi < -end_tolerance || *xi > 1.0 + end_tolerance) return std::nullopt;
  const Vec2<double> normal = segment_normal(segment_derivative(nodes, *xi));
  const double gap = dot(normal, x - segment_point(nodes, *xi));
  if (!std::isfinite(gap)) return std::nullopt; // a degenerate segment (coincident nodes)
  return MasterSegmentHit{index, *xi, gap};
}

} // namespace

MasterSegmentHit find_master_segment(const Eigen::Vector2d& x_s, std::span<const NodeTriple> segments) {
  for (int i = 0; i < 2; ++i)
    if (!std::isfinite(x_s[i])) throw friction_law::InputError("slave point coordinate (m)", x_s[i], "finite");
  const Vec2<double> x = to_vec2(x_s);
  MasterSegmentHit best;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::optional<MasterSegmentHit> hit = hit_on(segments[i], x, static_cast<int>(i));
    if (hit && (best.index < 0 || std::abs(hit->gap) < std::abs(best.gap))) best = *hit;
  }
  return best;
}

} // namespace fe_demo::contact
