// Abaqus user subroutine FRIC_COEF, Linux (gfortran) naming: the static friction coefficient
// mu_s(p) and d mu_s/d p at nBlock contact points. docs/plugin-guide.md.
//
//   FRIC_COEF(fCoef, fCoefDeriv, nBlock, nProps, nTemp, nFields, jFlags, rData, surfInt, surfSlv,
//             surfMst, props, slipRate, pressure, tempAvg, fieldAvg)
//   fCoef(nBlock), fCoefDeriv(nBlock,3): 1 = d mu/d slip rate, 2 = d mu/d p, 3 = d mu/d T.
//
// Written: fCoef(1..nBlock) and fCoefDeriv(1..nBlock,1..3) (slots 1 and 3 are 0: the law depends
// on neither). Read: nBlock, nProps, props, pressure. A negative pressure (a tensile contact) is
// evaluated at p = 0. A point without values (out of range under policy 2, NaN pressure) gets
// fCoef = 0 and zero derivatives, and the first such error is printed to stderr: FRIC_COEF has
// no PNEWDT. A bad PROPS or a missing law gives 0 at every point.
#include "abaqus_common.hpp"

#include "friction_law/abaqus_fric.h" // the definition below must match this declaration

#include <cstddef>

extern "C" FRICTION_LAW_API void fric_coef_(double* fcoef, double* fcoef_deriv, const int* nblock, const int* nprops,
                                            const int* /*ntemp*/, const int* /*nfields*/, const int* /*jflags*/,
                                            const double* /*rdata*/, const char* /*surfint*/, const char* /*surfslv*/,
                                            const char* /*surfmst*/, const double* props, const double* /*sliprate*/,
                                            const double* pressure, const double* /*tempavg*/,
                                            const double* /*fieldavg*/, std::size_t /*surfint_len*/,
                                            std::size_t /*surfslv_len*/, std::size_t /*surfmst_len*/) {
  const int nb = *nblock;
  if (nb <= 0) return;
  const std::size_t stride = static_cast<std::size_t>(nb);
  friction_law_contact contact;
  const bool props_ok = friction_law::abaqus::read_props(props, *nprops, contact, "FRIC_COEF");
  const friction_law_law* law = props_ok ? friction_law::abaqus::process_law() : nullptr;
  if (props_ok && law == nullptr)
    friction_law::abaqus::report("FRIC_COEF", "no law loaded (FRICTION_LAW_FILE or ./friction_law.json)");
  for (std::size_t k = 0; k < stride; ++k) {
    double mu = 0.0, dmu = 0.0;
    if (law != nullptr) {
      const double p = pressure[k] < 0.0 ? 0.0 : pressure[k];
      friction_law_evaluation e;
      const int status = friction_law_evaluate(law, p, contact.R_a, contact.E, contact.policy, &e, nullptr);
      if (status >= 0 && friction_law::abaqus::finite_pair(e.mu_s, e.dmu_dp)) {
        mu = e.mu_s;
        dmu = e.dmu_dp;
      } else if (status >= 0) {
        friction_law::abaqus::report("FRIC_COEF", "a non-finite coefficient was replaced by mu = 0");
      } else {
        friction_law::abaqus::report("FRIC_COEF",
                                     status == FRICTION_LAW_OUT_OF_RANGE
                                         ? "a point outside the law's validity box (policy 2 = error) got mu = 0"
                                         : "a point without a valid pressure got mu = 0");
      }
    }
    fcoef[k] = mu;
    fcoef_deriv[k] = 0.0;
    fcoef_deriv[stride + k] = dmu;
    fcoef_deriv[2 * stride + k] = 0.0;
  }
}
