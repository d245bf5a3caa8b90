// Cost of one single-asperity static friction solve (eq. 4.61, thesis §4.6) and of the pre-sliding
// curve. Inputs: Table 4.6 at F_n = 1 N; results recorded in docs/performance.md.
#include "friction_law/model/asperity.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace friction_law::model;

AsperityInputs with_adhesion() {
  AsperityInputs in = table_4_6_inputs(1.0);
  in.adhesion = Adhesion{.work_of_adhesion = 0.071, .viscoelastic_work_of_adhesion = 0.34}; // Table 4.3 W_v
  return in;
}

AsperityInputs with_ramp() {
  AsperityInputs in = table_4_6_inputs(1.0);
  in.normal.ramp_time = 1.0; // load rises over 1 s, then holds
  return in;
}

void solve(benchmark::State& state, const AsperityInputs& in) {
  for (auto _ : state) {
    StaticFriction r = solve_static_friction(in);
    benchmark::DoNotOptimize(r);
  }
  state.counters["t_max"] = solve_static_friction(in).t_max;
  state.counters["evals"] = solve_static_friction(in).iterations;
}

void BM_SolveTable46(benchmark::State& state) { solve(state, table_4_6_inputs(1.0)); }
void BM_SolveTable46Adhesion(benchmark::State& state) { solve(state, with_adhesion()); }
void BM_SolveTable46Ramp(benchmark::State& state) { solve(state, with_ramp()); }

void BM_PreSlidingCurve50(benchmark::State& state) {
  const AsperityInputs in = table_4_6_inputs(1.0);
  const StaticFriction r = solve_static_friction(in);
  for (auto _ : state) {
    auto curve = pre_sliding_curve(in, r, 50);
    benchmark::DoNotOptimize(curve.data());
    benchmark::ClobberMemory();
  }
}

// The same solve with the normal load varied every iteration, so that no result can be reused.
void BM_SolveTable46VaryingLoad(benchmark::State& state) {
  AsperityInputs in = table_4_6_inputs(1.0);
  double fn = 0.5;
  for (auto _ : state) {
    in.normal.normal_load = fn;
    StaticFriction r = solve_static_friction(in);
    benchmark::DoNotOptimize(r);
    fn = fn < 2.0 ? fn * 1.01 : 0.5;
  }
}

} // namespace

BENCHMARK(BM_SolveTable46);
BENCHMARK(BM_SolveTable46Adhesion);
BENCHMARK(BM_SolveTable46Ramp);
BENCHMARK(BM_SolveTable46VaryingLoad);
BENCHMARK(BM_PreSlidingCurve50);

BENCHMARK_MAIN();
