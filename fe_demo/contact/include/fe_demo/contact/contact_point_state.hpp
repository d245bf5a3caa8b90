#pragma once
// History of one contact quadrature point. The kernels return a trial state; the FE code
// commits it (copies it over the committed one) only when the load step converges, so a
// Newton iteration or a cut-back always restarts from the committed state.
#include "friction_law/friction_law.h"

namespace fe_demo::contact {

struct ContactPointState {
  friction_law_slip_state slip{}; // the stick/slip state of the C API
  bool active = false;            // in contact at the end of the increment
  // Segment contact only: the reference arc-length coordinate S [m] of the master material
  // point the slave point projects onto, and the caller's index of that master segment.
  // The rigid kernel leaves both as committed.
  double master_coordinate = 0.0;
  int master_segment = -1;
};

// The state of a point that has left the surface: the tangential spring is released (elastic
// slip 0, not sliding), as the C API's open branch does, so a contact that re-closes starts
// from a virgin pre-sliding curve. Accumulated slip and dissipation are kept.
inline ContactPointState released(const ContactPointState& committed) {
  ContactPointState s = committed;
  s.slip.elastic_slip[0] = s.slip.elastic_slip[1] = 0.0;
  s.slip.sliding = 0;
  s.active = false;
  return s;
}

} // namespace fe_demo::contact
