#pragma once
// Which master segment a slave point is in contact with: an O(n) scan, enough for the few
// hundred faces of the demo's contact boundaries.
#include "fe_demo/contact/segment_contact.hpp"

#include <Eigen/Core>

#include <span>

namespace fe_demo::contact {

struct MasterSegmentHit {
  int index = -1;   // into the list; -1: no segment has the point's projection inside it
  double xi = 0.0;  // the projection parameter, within [-1e-9, 1 + 1e-9]
  double gap = 0.0; // signed gap n . (x_s - x_m(xi)) [m]
};

// Among the segments on which the closest-point projection of x_s lands inside [0, 1] (1e-9
// tolerance at the ends, so a point over a shared node is not lost between two segments),
// the one with the smallest |gap|. Segments whose projection fails are skipped. Throws
// friction_law::InputError for a non-finite x_s.
// At a convex kink between two faces (Q2 faces meet with C0 continuity only) a point outside
// the master in the wedge between the two end normals projects beyond both segments and is
// reported as -1 (not in contact); such a point is never deeper than the kink's node itself.
MasterSegmentHit find_master_segment(const Eigen::Vector2d& x_s, std::span<const NodeTriple> segments);

} // namespace fe_demo::contact
