// Abaqus/Explicit user subroutine VFRICTION, Linux (gfortran) naming: the static friction limit
// tau_s(p) as tangential forces at nBlock contact points. docs/plugin-guide.md.
//
//   VFRICTION(fTangential, state, nBlock, nBlockAnal, nBlockEdge, nNodState, nNodSlv, nNodMst,
//             nFricDir, nDir, nStates, nProps, nTemp, nFields, jFlags, rData, surfInt, surfSlv,
//             surfMst, jConSlvUid, jConMstUid, props, dSlipFric, fStickForce, fTangPrev, fNormal,
//             areaCont, dircosN, dircosSl, shapeSlv, shapeMst, coordSlv, coordMst, velSlv, velMst,
//             tempSlv, tempMst, fieldSlv, fieldMst)
//
// Per point k, in the local frictional axes (axis 1 along the slip direction dircosSl):
//   p = fNormal(k)/areaCont(k), F_lim = tau_s(p) areaCont(k),
//   fTangential(1,k) = -min(F_lim, fStickForce(k)), fTangential(2..nFricDir,k) = 0.
// fStickForce is the force Abaqus needs to stop the slip of the increment, so a point under the
// limit sticks. No contact (fNormal <= 0 or areaCont <= 0): zero force. A point without values
// (out of range under policy 2, NaN) gets zero force and the first error goes to stderr
// (VFRICTION has no cut-back request). The limiting displacement is not used: in Explicit the
// stick is enforced by Abaqus's kinematic contact, so no tangential spring is needed.
//
// Written: fTangential(1..nFricDir, 1..nBlock). state is not read or written. Read: nBlock,
// nFricDir, nProps, props, fStickForce, fNormal, areaCont.
#include "abaqus_common.hpp"

#include "friction_law/abaqus_fric.h" // the definition below must match this declaration

#include <algorithm>
#include <cstddef>
#include <limits>

extern "C" FRICTION_LAW_API void
vfriction_(double* ftangential, double* /*state*/, const int* nblock, const int* /*nblockanal*/,
           const int* /*nblockedge*/, const int* /*nnodstate*/, const int* /*nnodslv*/, const int* /*nnodmst*/,
           const int* nfricdir, const int* /*ndir*/, const int* /*nstates*/, const int* nprops, const int* /*ntemp*/,
           const int* /*nfields*/, const int* /*jflags*/, const double* /*rdata*/, const char* /*surfint*/,
           const char* /*surfslv*/, const char* /*surfmst*/, const int* /*jconslvuid*/, const int* /*jconmstuid*/,
           const double* props, const double* /*dslipfric*/, const double* fstickforce, const double* /*ftangprev*/,
           const double* fnormal, const double* areacont, const double* /*dircosn*/, const double* /*dircossl*/,
           const double* /*shapeslv*/, const double* /*shapemst*/, const double* /*coordslv*/,
           const double* /*coordmst*/, const double* /*velslv*/, const double* /*velmst*/, const double* /*tempslv*/,
           const double* /*tempmst*/, const double* /*fieldslv*/, const double* /*fieldmst*/,
           std::size_t /*surfint_len*/, std::size_t /*surfslv_len*/, std::size_t /*surfmst_len*/) {
  const int nb = *nblock, nf = *nfricdir;
  if (nb <= 0 || nf <= 0) return;
  friction_law_contact contact;
  const bool props_ok = friction_law::abaqus::read_props(props, *nprops, contact, "VFRICTION");
  const friction_law_law* law = props_ok ? friction_law::abaqus::process_law() : nullptr;
  if (props_ok && law == nullptr)
    friction_law::abaqus::report("VFRICTION", "no law loaded (FRICTION_LAW_FILE or ./friction_law.json)");
  // The law for a chunk of points in one array call (SIMD inside, one R_a and E per contact pair),
  // then the force point by point. A point without contact is evaluated at a NaN pressure (cheap,
  // status invalid input) and neither read nor reported.
  constexpr std::size_t chunk = 128;
  double pressure[chunk];
  friction_law_evaluation e[chunk];
  for (std::size_t k0 = 0; k0 < static_cast<std::size_t>(nb); k0 += chunk) {
    const std::size_t m = std::min(chunk, static_cast<std::size_t>(nb) - k0);
    if (law != nullptr) {
      for (std::size_t i = 0; i < m; ++i) {
        const double fn = fnormal[k0 + i], area = areacont[k0 + i];
        pressure[i] = fn > 0.0 && area > 0.0 ? fn / area : std::numeric_limits<double>::quiet_NaN();
      }
      friction_law_evaluate_array(law, m, pressure, &contact.R_a, 1, &contact.E, 1, contact.policy, e, nullptr);
    }
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t k = k0 + i;
      double force = 0.0;
      const double fn = fnormal[k], area = areacont[k];
      if (law != nullptr && fn > 0.0 && area > 0.0) {
        const int status = e[i].status;
        if (status >= 0) {
          force = friction_law::abaqus::friction_force(e[i].tau_s * area, fstickforce[k]);
        } else {
          friction_law::abaqus::report(
              "VFRICTION", status == FRICTION_LAW_OUT_OF_RANGE
                               ? "a point outside the law's validity box (policy 2 = error) got zero friction"
                               : "a point with an invalid pressure got zero friction");
        }
      }
      double* f = ftangential + k * static_cast<std::size_t>(nf);
      f[0] = -force;
      for (int j = 1; j < nf; ++j) f[j] = 0.0;
    }
  }
}
