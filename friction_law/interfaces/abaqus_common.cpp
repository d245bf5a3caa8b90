#include "abaqus_common.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace friction_law::abaqus {

namespace {

struct LawDeleter {
  void operator()(friction_law_law* l) const noexcept { friction_law_free(l); }
};

std::unique_ptr<friction_law_law, LawDeleter> load_process_law() noexcept {
  const char* env = std::getenv("FRICTION_LAW_FILE");
  const char* path = env != nullptr && env[0] != '\0' ? env : "friction_law.json";
  char error[1024];
  friction_law_law* law = nullptr;
  const int status = friction_law_load_file(path, &law, error, sizeof error);
  if (status != FRICTION_LAW_OK) {
    std::fprintf(stderr, "static-friction: cannot load the law file '%s' (%s): %s\n", path,
                 friction_law_status_name(status), error);
    return nullptr;
  }
  return std::unique_ptr<friction_law_law, LawDeleter>(law);
}

// One flag per entry point: the three names below are the only callers.
std::atomic<bool> reported_fric{false}, reported_fric_coef{false}, reported_vfriction{false}, reported_other{false};

std::atomic<bool>& flag_for(const char* entry) noexcept {
  if (std::strcmp(entry, "FRIC") == 0) return reported_fric;
  if (std::strcmp(entry, "FRIC_COEF") == 0) return reported_fric_coef;
  if (std::strcmp(entry, "VFRICTION") == 0) return reported_vfriction;
  return reported_other;
}

} // namespace

const friction_law_law* process_law() noexcept {
  static const std::unique_ptr<friction_law_law, LawDeleter> law = load_process_law();
  return law.get();
}

void report(const char* entry, const char* message) noexcept {
  if (flag_for(entry).exchange(true)) return;
  std::fprintf(stderr, "static-friction %s: %s (reported once; later errors are not printed)\n", entry, message);
}

bool read_props(const double* props, int nprops, friction_law_contact& contact, const char* entry) noexcept {
  if (nprops < 3 || props == nullptr) {
    report(entry, "NPROPS must be >= 3: PROPS(1) = R_a [m], PROPS(2) = E [Pa], PROPS(3) = policy (0 clamp, 1 "
                  "extrapolate, 2 error)");
    return false;
  }
  const double ra = props[0], e = props[1], policy = props[2];
  if (!(std::isfinite(ra) && ra > 0.0)) {
    report(entry, "PROPS(1) = R_a must be a finite number > 0 in m");
    return false;
  }
  if (!(std::isfinite(e) && e > 0.0)) {
    report(entry, "PROPS(2) = E must be a finite number > 0 in Pa");
    return false;
  }
  if (!(policy == 0.0 || policy == 1.0 || policy == 2.0)) {
    report(entry, "PROPS(3) = out-of-range policy must be 0 (clamp), 1 (extrapolate) or 2 (error)");
    return false;
  }
  friction_law_contact_init(&contact, ra, e);
  contact.policy = static_cast<int>(policy);
  if (nprops >= 4) {
    if (!(std::isfinite(props[3]) && props[3] > 0.0 && props[3] <= 1.0)) {
      report(entry, "PROPS(4) = mu_d/mu_s must be in (0, 1]");
      return false;
    }
    contact.dynamic_ratio = props[3];
  }
  if (nprops >= 5) {
    if (!(std::isfinite(props[4]) && props[4] > 0.0)) {
      report(entry, "PROPS(5) = delta_min must be a finite number > 0 in m");
      return false;
    }
    contact.delta_min = props[4];
  }
  return true;
}

bool finite_pair(double a, double b) noexcept { return std::isfinite(a) && std::isfinite(b); }

double friction_force(double limit, double stick) noexcept {
  double force = stick < limit ? stick : limit; // a NaN stick force falls through to the limit
  if (!std::isfinite(force)) {
    report("VFRICTION", "a point whose friction force is not finite (tau_s * area overflowed) got zero friction");
    return 0.0;
  }
  return force >= 0.0 ? force : 0.0;
}

} // namespace friction_law::abaqus
