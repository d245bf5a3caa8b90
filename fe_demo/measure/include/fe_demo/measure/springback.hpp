#pragma once
// The springback measurement of a forming run: the formed radius of the loaded strip over its
// constant-curvature arc, then the radius of the released strip over the nodes of that same arc
// (the released strip's curvature varies along them, and an arc selected afresh would slide
// along it with tiny changes of the shape; docs/fe-demo-measure.md, "After springback"), and for
// comparison the radius over an arc selected afresh on the released strip.
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace fe_demo::measure {

using Midline = std::vector<Eigen::Vector2d>; // strip mid-line nodes, ordered along the strip [m]

// The arc of the strip mid-line a formed radius is fitted over (mid-line node indices, inclusive).
struct FormedArc {
  bool found = false; // false: no curved arc (e.g. before any bending)
  std::size_t first = 0, last = 0;
  double radius = 0.0; // [m]
  double angle = 0.0;  // the arc's angle [rad]
};

// The mid-line's own constant-curvature arc and its radius (centre on the symmetry axis x = 0);
// not found for fewer than 5 nodes or a strip with no curved arc.
FormedArc formed_arc(const Midline& midline);

// The radius of `midline` fitted over the nodes of `arc` (found on another state of the strip);
// NaN when the arc was not found, does not fit in `midline`, or the fit fails.
double radius_over(const FormedArc& arc, const Midline& midline);

class Springback {
public:
  void measure_loaded(Midline midline);   // at the end of loading
  void measure_released(Midline midline); // after the release

  const FormedArc& loaded_arc() const { return loaded_arc_; }
  double radius() const { return radius_; }                       // over the loaded arc [m]; 0 before the release
  double reselected_radius() const { return reselected_radius_; } // over its own arc [m]; 0 before the release
  const Midline& loaded_midline() const { return loaded_; }
  const Midline& released_midline() const { return released_; }

private:
  Midline loaded_, released_;
  FormedArc loaded_arc_;
  double radius_ = 0.0;
  double reselected_radius_ = 0.0;
};

} // namespace fe_demo::measure
