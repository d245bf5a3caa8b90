#include "friction_law/model/bem_contact.hpp"

#include "bem_compliance.hpp"
#include "bem_polonsky_keer.hpp"
#include "friction_law/model/input_error.hpp"
#include "friction_law/model/root_finding.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace friction_law::model {
namespace detail {

class BemSolverImpl {
public:
  BemSolverImpl(std::size_t nx, std::size_t ny, double dx, double dy, bool periodic)
      : dx_(dx), dy_(dy), compliance_(nx, ny, dx, dy, periodic) {}
  double dx_, dy_;
  Compliance compliance_;
  PkWorkspace work_;
};

} // namespace detail

namespace {

void validate_grid(std::size_t nx, std::size_t ny, double dx, double dy, bool periodic) {
  if (nx < 2) throw InputError("BEM grid nx", static_cast<double>(nx), ">= 2");
  if (ny < 2) throw InputError("BEM grid ny", static_cast<double>(ny), ">= 2");
  require_positive("BEM grid dx", dx);
  require_positive("BEM grid dy", dy);
  // FFTW takes int sizes; the padded non-periodic grid is four times larger.
  const double points = static_cast<double>(nx) * static_cast<double>(ny) * (periodic ? 1.0 : 4.0);
  if (points > 268435456.0) throw InputError("BEM FFT grid points", points, "<= 2^28");
}

void validate_options(const BemOptions& o) {
  require_open_range("BEM relative_tolerance", o.relative_tolerance, 0.0, 1.0);
  if (o.max_iterations < 1) throw InputError("BEM max_iterations", o.max_iterations, ">= 1");
}

double height_range(const HeightMap& s) {
  const auto [lo, hi] = std::minmax_element(s.heights().begin(), s.heights().end());
  return *hi - *lo;
}

double max_height(const HeightMap& s) { return *std::max_element(s.heights().begin(), s.heights().end()); }

// A warm start must come from the same grid and carry a valid pressure field.
const std::vector<double>* warm_pressure(const BemSolution* warm, const HeightMap& s) {
  if (!warm) return nullptr;
  if (warm->nx != s.nx() || warm->ny != s.ny() || warm->pressure.size() != s.size())
    throw InputError("BEM warm_start grid points", static_cast<double>(warm->pressure.size()),
                     "the surface's grid (" + std::to_string(s.nx()) + " x " + std::to_string(s.ny()) + ")");
  for (double p : warm->pressure)
    if (!(std::isfinite(p) && p >= 0.0)) throw InputError("BEM warm_start pressure", p, "finite and >= 0");
  return &warm->pressure;
}

bool has_load(const std::vector<double>& p) {
  return std::any_of(p.begin(), p.end(), [](double v) { return v > 0.0; });
}

[[noreturn]] void throw_not_converged(const detail::PkResult& r, double tolerance) {
  std::ostringstream out;
  out << "BEM solve did not converge: residual " << r.residual << " > tolerance " << tolerance << " after "
      << r.iterations << " iterations";
  throw NumericalError(out.str());
}

// Gap, load, areas and extremes of a converged solve (see BemSolution for the definitions).
BemSolution assemble(const HeightMap& s, detail::PkResult&& r, double tolerance) {
  if (!r.converged) throw_not_converged(r, tolerance);
  BemSolution out;
  out.nx = s.nx(), out.ny = s.ny(), out.dx = s.dx(), out.dy = s.dy();
  out.gap.resize(s.size());
  double p_sum = 0.0, g_sum = 0.0;
  std::size_t contact = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double p = r.pressure[i];
    out.gap[i] = p > 0.0 ? 0.0 : std::max(0.0, r.flat_height - s.heights()[i] + r.displacement[i]);
    p_sum += p, g_sum += out.gap[i];
    out.max_pressure = std::max(out.max_pressure, p);
    if (p > 0.0) ++contact;
  }
  const double cell = s.dx() * s.dy();
  out.total_load = require_finite_result("BEM total load", p_sum * cell);
  out.approach = require_finite_result("BEM approach", max_height(s) - r.flat_height);
  out.mean_gap = require_finite_result("BEM mean gap", g_sum / static_cast<double>(s.size()));
  out.contact_area = static_cast<double>(contact) * cell;
  out.area_fraction = static_cast<double>(contact) / static_cast<double>(s.size());
  out.iterations = r.iterations;
  out.residual = r.residual;
  out.converged = true;
  out.pressure = std::move(r.pressure);
  return out;
}

// The flat clear of the surface (approach <= 0): no pressure, the undeformed gap.
BemSolution no_contact(const HeightMap& s, double flat) {
  const std::vector<double> displacement(s.size(), 0.0);
  detail::PkResult r{std::vector<double>(s.size(), 0.0), displacement, flat, 0, 0.0, true};
  return assemble(s, std::move(r), 1.0);
}

} // namespace

BemSolver::BemSolver(std::size_t nx, std::size_t ny, double dx, double dy, bool periodic) {
  validate_grid(nx, ny, dx, dy, periodic);
  impl_ = std::make_unique<detail::BemSolverImpl>(nx, ny, dx, dy, periodic);
}
BemSolver::~BemSolver() = default;
BemSolver::BemSolver(BemSolver&&) noexcept = default;
BemSolver& BemSolver::operator=(BemSolver&&) noexcept = default;

std::size_t BemSolver::nx() const noexcept { return impl_->compliance_.nx(); }
std::size_t BemSolver::ny() const noexcept { return impl_->compliance_.ny(); }
double BemSolver::dx() const noexcept { return impl_->dx_; }
double BemSolver::dy() const noexcept { return impl_->dy_; }
bool BemSolver::periodic() const noexcept { return impl_->compliance_.periodic(); }

namespace {

void validate_surface(const BemSolver& solver, const HeightMap& s, double modulus, const BemOptions& o) {
  if (s.nx() != solver.nx() || s.ny() != solver.ny())
    throw InputError("BEM surface nx", static_cast<double>(s.nx()),
                     "the solver's grid (" + std::to_string(solver.nx()) + " x " + std::to_string(solver.ny()) + ")");
  if (s.dx() != solver.dx()) throw InputError("BEM surface dx", s.dx(), "the solver's spacing");
  if (s.dy() != solver.dy()) throw InputError("BEM surface dy", s.dy(), "the solver's spacing");
  require_positive("BEM reduced modulus E*", modulus);
  validate_options(o);
  // A flat surface has no scale for the residual (and, periodic, a trivial uniform solution).
  if (!(height_range(s) > 0.0)) throw InputError("BEM surface height range", height_range(s), "> 0 (not flat)");
}

} // namespace

BemSolution BemSolver::solve_under_load(const HeightMap& s, double modulus, double load, const BemOptions& o,
                                        const BemSolution* warm) {
  validate_surface(*this, s, modulus, o);
  require_positive("BEM total load", load);
  const auto* start = warm_pressure(warm, s);
  // Cold start: PK's uniform pressure; the iteration releases the cells that pull on the flat.
  std::vector<double> p = start && has_load(*start) ? *start : std::vector<double>(s.size(), 1.0);
  detail::PkProblem pr{s.heights(),          1.0 / modulus,   true, load / (s.dx() * s.dy()), 0.0,
                       o.relative_tolerance, o.max_iterations};
  return assemble(s, detail::solve_polonsky_keer(impl_->compliance_, pr, std::move(p), impl_->work_),
                  o.relative_tolerance);
}

BemSolution BemSolver::solve_at_approach(const HeightMap& s, double modulus, double approach, const BemOptions& o,
                                         const BemSolution* warm) {
  validate_surface(*this, s, modulus, o);
  if (!std::isfinite(approach)) throw InputError("BEM approach", approach, "finite");
  const auto* start = warm_pressure(warm, s);
  const double flat = max_height(s) - approach;
  if (approach <= 0.0) return no_contact(s, flat);
  std::vector<double> p(s.size(), 0.0);
  if (start && has_load(*start)) {
    p = *start;
  } else {
    // Cold start: each overlapping cell pushed back on its own, p = E*·overlap/K_ii (too stiff a
    // guess, since neighbours help, but of the right order; CG corrects it).
    const double stiffness = modulus / impl_->compliance_.self_compliance();
    for (std::size_t i = 0; i < s.size(); ++i) p[i] = stiffness * std::max(0.0, s.heights()[i] - flat);
  }
  detail::PkProblem pr{s.heights(), 1.0 / modulus, false, 0.0, flat, o.relative_tolerance, o.max_iterations};
  return assemble(s, detail::solve_polonsky_keer(impl_->compliance_, pr, std::move(p), impl_->work_),
                  o.relative_tolerance);
}

BemSolution BemSolver::solve_at_mean_gap(const HeightMap& s, double modulus, double mean_gap, const BemOptions& o,
                                         const BemSolution* warm) {
  validate_surface(*this, s, modulus, o);
  require_positive("BEM mean gap", mean_gap);
  const double untouched = max_height(s) - mean_height(s); // mean gap when the flat first touches
  if (mean_gap >= untouched) return no_contact(s, mean_height(s) + mean_gap);
  // Periodic: u has zero mean, so the mean gap fixes the flat directly (z_f = mean(h) + mean gap).
  if (periodic()) return solve_at_approach(s, modulus, untouched - mean_gap, o, warm);
  // Non-periodic: mean(u) > 0 grows with the approach; f(δ) = target − mean gap(δ) rises with δ.
  // Bracket from the rigid estimate (no deformation), which is too small, by doubling.
  BemSolution last = warm ? *warm : BemSolution{};
  const BemSolution* hint = warm;
  int iterations = 0;
  auto f = [&](double approach) {
    last = solve_at_approach(s, modulus, approach, o, hint);
    hint = &last;
    iterations += last.iterations;
    return mean_gap - last.mean_gap;
  };
  double lo = 0.0, f_lo = mean_gap - untouched;
  double hi = untouched - mean_gap, f_hi = f(hi);
  for (int k = 0; f_hi < 0.0; ++k) {
    if (k == 60) throw NumericalError("BEM: no approach found for mean gap " + std::to_string(mean_gap));
    lo = hi, f_lo = f_hi;
    hi *= 2.0;
    f_hi = f(hi);
  }
  const double tolerance = o.relative_tolerance * height_range(s);
  const auto root = find_bracketed_root(f, lo, hi, f_lo, f_hi, 1e-14, tolerance, 200);
  if (!root.converged)
    throw NumericalError("BEM: mean-gap root search did not converge (mean gap off by " + std::to_string(root.fx) +
                         " m)");
  // The last evaluation need not be the root's; solve there once more (warm, so cheap).
  if (std::abs(mean_gap - last.mean_gap) > tolerance) f(root.x);
  last.iterations = iterations;
  return last;
}

BemSolution solve_bem_under_load(const HeightMap& surface, double reduced_modulus, double total_load,
                                 const BemOptions& options, const BemSolution* warm_start) {
  BemSolver solver(surface.nx(), surface.ny(), surface.dx(), surface.dy(), options.periodic);
  return solver.solve_under_load(surface, reduced_modulus, total_load, options, warm_start);
}

BemSolution solve_bem_at_mean_gap(const HeightMap& surface, double reduced_modulus, double mean_gap,
                                  const BemOptions& options, const BemSolution* warm_start) {
  BemSolver solver(surface.nx(), surface.ny(), surface.dx(), surface.dy(), options.periodic);
  return solver.solve_at_mean_gap(surface, reduced_modulus, mean_gap, options, warm_start);
}

} // namespace friction_law::model
