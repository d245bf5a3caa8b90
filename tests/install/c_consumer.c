/* A C11 program built with `cc $(pkg-config --cflags --libs static_friction)` against the
 * installed prefix: mu_s tau_s delta_l of a law file at each pressure, 17 significant digits. */
#include <friction_law/friction_law.h>

#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  if (argc < 5) return fprintf(stderr, "usage: c_consumer LAW R_a E p...\n"), 2;
  friction_law_law* law = NULL;
  char error[512];
  if (friction_law_load_file(argv[1], &law, error, sizeof error) != FRICTION_LAW_OK)
    return fprintf(stderr, "%s\n", error), 1;
  const double R_a = strtod(argv[2], NULL), E = strtod(argv[3], NULL);
  for (int i = 4; i < argc; ++i) {
    friction_law_evaluation e;
    if (friction_law_evaluate(law, strtod(argv[i], NULL), R_a, E, FRICTION_LAW_POLICY_DEFAULT, &e, NULL) < 0)
      return fprintf(stderr, "%s\n", friction_law_status_name(e.status)), 1;
    printf("%.17g %.17g %.17g\n", e.mu_s, e.tau_s, e.delta_l);
  }
  friction_law_free(law);
  return 0;
}
