/* Stands in for Abaqus: loads the site's user library (built from user.f against the installed
 * libstatic_friction.so) with dlopen, finds FRIC through it, and calls the site's routine.
 * Prints the stick stiffness and the slip traction with 17 significant digits.
 *   abaqus_host LIBUSER p R_a E dgam_stick dgam_slip */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

typedef void sitefr_t(const double*, const double*, const double*, const double*, const double*, double*, double*,
                      int*);

int main(int argc, char** argv) {
  if (argc != 7) return fprintf(stderr, "usage: abaqus_host LIBUSER p R_a E dgam_stick dgam_slip\n"), 2;
  void* user = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!user) return fprintf(stderr, "%s\n", dlerror()), 1;
  if (!dlsym(user, "fric_")) return fprintf(stderr, "fric_ does not resolve through the user library\n"), 1;
  sitefr_t* sitefr = (sitefr_t*)dlsym(user, "sitefr_");
  if (!sitefr) return fprintf(stderr, "%s\n", dlerror()), 1;
  double v[5];
  for (int i = 0; i < 5; ++i) v[i] = strtod(argv[i + 2], NULL);
  double stiffness = 0.0, slip_traction = 0.0;
  int lm = -9;
  sitefr(&v[0], &v[1], &v[2], &v[3], &v[4], &stiffness, &slip_traction, &lm);
  if (lm != 0) return fprintf(stderr, "FRIC returned LM = %d or asked for a cut-back\n", lm), 1;
  printf("%.17g %.17g\n", stiffness, slip_traction);
  dlclose(user);
  return 0;
}
