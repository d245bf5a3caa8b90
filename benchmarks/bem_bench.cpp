// Cost of one periodic BEM contact solve (Polonsky–Keer CG, tolerance 1e-8, cold start) against
// grid size, at about 3 % and 13 % contact area, plus a warm-started load path. Results and the
// command line: docs/performance-bem.md.
//
// Surfaces: band-limited self-affine, H = 0.8, R_q = 1 µm, Δx = 1 µm, λ_short = 16 Δx,
// λ_long = L/2 (the surfaces of tests/model/bem_contact_test.cpp), E* = 10 MPa. The loads are
// p̄ = 0.013 and 0.062 E* h'_rms; the counter `area` reports the contact fraction reached.
//
// Threads: FFTW runs single-threaded here. ->Threads(2) runs two independent solves at once, one
// BemSolver per thread (the way a load or time sweep uses both cores); it shows what memory
// bandwidth sharing costs each solve.
#include "friction_law/model/bem_contact.hpp"
#include "friction_law/model/surface_analysis.hpp"
#include "friction_law/model/surface_generation.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <mutex>

namespace {

using namespace friction_law::model;

constexpr double e_star = 1e7, spacing = 1e-6;

struct Case {
  HeightMap surface;
  double slope; // h'_rms = sqrt(m2x + m2y)
};

const Case& bench_case(std::size_t n) {
  static std::mutex mutex;
  static std::map<std::size_t, std::unique_ptr<Case>> cases;
  const std::lock_guard lock(mutex);
  auto& c = cases[n];
  if (!c) {
    SelfAffineSurfaceSpec spec;
    spec.nx = spec.ny = n;
    spec.dx = spec.dy = spacing;
    spec.rq = 1e-6;
    spec.hurst = 0.8;
    spec.lambda_short = 16.0 * spacing;
    spec.lambda_long = 0.5 * static_cast<double>(n) * spacing;
    HeightMap h = generate_self_affine_surface(spec);
    const auto m = spectral_moments(h);
    c = std::make_unique<Case>(Case{std::move(h), std::sqrt(m.m2x + m.m2y)});
  }
  return *c;
}

// Bytes a periodic solve holds while it iterates: four nx·ny double arrays (p, u, g, t; K t stays
// in the FFT buffer), the FFT work area (nx·ny doubles plus ny·(nx/2+1) complex) and the kernel
// (ny·(nx/2+1) doubles). Not counted: the caller's height map and the returned pressure and gap
// (8 bytes per cell each).
double solve_bytes(std::size_t n) {
  const double cells = static_cast<double>(n * n), half = static_cast<double>(n * (n / 2 + 1));
  return cells * (4 * 8 + 8) + half * (16 + 8);
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Counters are averaged over threads (kAvgThreads), so a Threads(2) row shows one solve's figures.
void report(benchmark::State& state, std::size_t n, const BemSolution& s, double cpu_per_solve) {
  const double cells = static_cast<double>(n * n);
  const auto avg = benchmark::Counter::kAvgThreads;
  state.counters["area"] = benchmark::Counter(s.area_fraction, avg);
  state.counters["iters"] = benchmark::Counter(s.iterations, avg);
  state.counters["cpu_s"] = benchmark::Counter(cpu_per_solve, avg);
  // CPU time per CG iteration over N log2 N [ns]: constant when the cost grows as N log N.
  state.counters["ns_per_it_NlogN"] =
      benchmark::Counter(1e9 * cpu_per_solve / (s.iterations * cells * std::log2(cells)), avg);
  state.counters["MiB"] = benchmark::Counter(solve_bytes(n) / (1024.0 * 1024.0), avg);
}

void BM_BemSolve(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double load_ratio = static_cast<double>(state.range(1)) * 1e-3; // p̄/(E* h'_rms)
  const Case& c = bench_case(n);
  BemSolver solver(n, n, spacing, spacing, true); // kernel set-up is not timed
  const double load = load_ratio * e_star * c.slope * c.surface.length_x() * c.surface.length_y();
  BemSolution s;
  double cpu = 0.0;
  long solves = 0;
  for (auto _ : state) {
    const double t0 = thread_cpu_seconds();
    s = solver.solve_under_load(c.surface, e_star, load);
    cpu += thread_cpu_seconds() - t0;
    ++solves;
    benchmark::DoNotOptimize(s.pressure.data());
  }
  report(state, n, s, cpu / static_cast<double>(solves));
}

void grid_sizes(benchmark::internal::Benchmark* b) {
  for (long n : {128, 256, 512, 1024})
    for (long ratio : {13, 62}) b->Args({n, ratio});
}
BENCHMARK(BM_BemSolve)
    ->Apply(grid_sizes)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Threads(1)
    ->Threads(2)
    ->MinTime(0.3);

// Ten loads from 1 % to 13 % contact on 512², each warm-started from the previous solution:
// reports the mean iterations per solve along a path.
void BM_BemLoadPath512(benchmark::State& state) {
  const Case& c = bench_case(512);
  BemSolver solver(512, 512, spacing, spacing, true);
  const double unit = e_star * c.slope * c.surface.length_x() * c.surface.length_y();
  int iterations = 0;
  for (auto _ : state) {
    iterations = 0;
    BemSolution previous;
    const BemSolution* warm = nullptr;
    for (int k = 0; k < 10; ++k) {
      previous = solver.solve_under_load(c.surface, e_star, unit * 0.005 * std::pow(12.0, k / 9.0), {}, warm);
      warm = &previous;
      iterations += previous.iterations;
    }
  }
  state.counters["iters_per_solve"] = iterations / 10.0;
}
BENCHMARK(BM_BemLoadPath512)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
