#pragma once
// What the Abaqus-compatible entry points (FRIC, FRIC_COEF, VFRICTION) share: the law of the
// process, the PROPS of the contact property, and the error path. docs/plugin-guide.md.
#include "friction_law/friction_law.h"

namespace friction_law::abaqus {

// The law named by FRICTION_LAW_FILE, else ./friction_law.json, loaded on the first call from any
// thread (a function-local static: initialised exactly once, thread-safe since C++11). NULL if it
// could not be loaded; the reason went to stderr once.
//
// This process-wide cache is not mutable global state in the API's sense: it is written once, at
// its initialisation, and only read afterwards, so threads share it without locks and every
// result depends only on the law file and the arguments. The C API itself (friction_law.h) keeps
// no such cache; this one exists because a solver's FRIC has no argument to carry a handle.
const friction_law_law* process_law() noexcept;

// PROPS(1) = R_a [m] > 0, PROPS(2) = E [Pa] > 0, PROPS(3) = policy (0 clamp, 1 extrapolate,
// 2 error, exactly), optional PROPS(4) = mu_d/mu_s in (0, 1] (default 1), PROPS(5) = delta_min
// [m] > 0 (default 1e-9). NPROPS >= 3. Returns false (and reports once) on a bad PROPS.
bool read_props(const double* props, int nprops, friction_law_contact& contact, const char* entry) noexcept;

// Writes "static-friction <entry>: <message>" to stderr, at most once per entry point and process
// (a solver calls the entry point millions of times; one line tells the analyst what is wrong).
void report(const char* entry, const char* message) noexcept;

// True when both values are finite: the last check before FRIC_COEF writes a coefficient.
bool finite_pair(double a, double b) noexcept;

// The magnitude of VFRICTION's tangential force: min(F_lim, F_stick), finite and >= 0. F_lim =
// tau_s * area overflows to inf for huge areas; a NaN or infinite stick force then leaves no finite
// force, and the point gets zero friction with a report (VFRICTION has no cut-back request). A NaN
// stick force under a finite limit gives the limit; a negative one gives 0.
double friction_force(double limit, double stick) noexcept;

} // namespace friction_law::abaqus
