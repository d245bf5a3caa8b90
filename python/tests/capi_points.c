/* Reference values for the Python tests, straight from the C API as the bindings call it: the
 * evaluations at the given pressures in one friction_law_evaluate_array call (one R_a and E for
 * all, so several points take the SIMD batch), or a sequence of 1D stick/slip increments from a
 * fresh state through friction_law_stick_slip, as hexadecimal floats (exact), one point per line.
 *   capi_points eval LAW R_a E p...
 *   capi_points stick_slip LAW R_a E p du... */
#include "friction_law/friction_law.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { max_points = 64 };

static int evaluate(const friction_law_law* law, double R_a, double E, int n, char** p) {
  if (n > max_points) return fprintf(stderr, "eval: at most %d pressures\n", max_points), 1;
  double pressure[max_points];
  friction_law_evaluation e[max_points];
  for (int i = 0; i < n; ++i) pressure[i] = strtod(p[i], NULL);
  friction_law_evaluate_array(law, (size_t)n, pressure, &R_a, 1, &E, 1, FRICTION_LAW_POLICY_DEFAULT, e, NULL);
  for (int i = 0; i < n; ++i)
    printf("%a %a %a %a %a %a %d %d\n", e[i].mu_s, e[i].tau_s, e[i].delta_l, e[i].dmu_dp, e[i].dtau_dp, e[i].ddelta_dp,
           e[i].in_range, e[i].status);
  return 0;
}

static int stick_slip(const friction_law_law* law, double R_a, double E, double p, int n, char** du) {
  friction_law_contact contact;
  friction_law_contact_init(&contact, R_a, E);
  friction_law_slip_state state = {{0.0, 0.0}, 0.0, 0.0, 0};
  for (int i = 0; i < n; ++i) {
    friction_law_stick_slip_input in = {p, {strtod(du[i], NULL), 0.0}, 0};
    friction_law_stick_slip_result r;
    const int status = friction_law_stick_slip(law, 1, &contact, &in, &state, &r, NULL);
    if (status < 0) return fprintf(stderr, "stick/slip: %s\n", friction_law_status_name(status)), 1;
    printf("%a %a %a %a %a %a %a %d\n", r.traction[0], r.dtau_dgamma[0], r.plastic_slip[0], r.mu_s, r.traction_limit,
           r.state.elastic_slip[0], r.state.dissipation, r.branch);
    state = r.state;
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 6) return fprintf(stderr, "usage: capi_points eval|stick_slip LAW R_a E values...\n"), 2;
  friction_law_law* law = NULL;
  char error[512];
  if (friction_law_load_file(argv[2], &law, error, sizeof error) != FRICTION_LAW_OK)
    return fprintf(stderr, "%s\n", error), 1;
  const double R_a = strtod(argv[3], NULL), E = strtod(argv[4], NULL);
  const int rc = strcmp(argv[1], "eval") == 0 ? evaluate(law, R_a, E, argc - 5, argv + 5)
                                              : stick_slip(law, R_a, E, strtod(argv[5], NULL), argc - 6, argv + 6);
  friction_law_free(law);
  return rc;
}
