// Cost of one stick/slip update (docs/theory/stick-slip.md), 1D and 2D, on each branch, and of a
// batch of 4096 points. Results: docs/performance-stick-slip.md. Target: <= 100 ns per update.
#include "friction_law/runtime/stick_slip.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using namespace friction_law::runtime;

// tau_s = 0.0082 p^1.28 (the thesis's FE law), delta_l = 2e-9 p^0.4, as a law evaluator would give.
LawPoint law_at(double p) {
  const double tau = 0.0082 * std::pow(p, 1.28), delta = 2e-9 * std::pow(p, 0.4);
  return {tau, 1.28 * tau / p, delta, 0.4 * delta / p};
}

// Alternating increments of +-f delta_l from a stretched spring: f < 1 sticks, f > 1 slips.
void single(benchmark::State& state, int n, double f) {
  const double p = 1e6;
  const LawPoint lp = law_at(p);
  const double d = lp.delta_l;
  StickSlipInput in{lp, p, {f * d, n == 2 ? 0.5 * f * d : 0.0}, false};
  const SlipState start{{0.1 * d, 0.0}, 0.0, 0.0, false};
  StickSlipResult out;
  for (auto _ : state) {
    in.slip_increment[0] = -in.slip_increment[0]; // changes every call: nothing can be hoisted
    benchmark::DoNotOptimize(in);
    benchmark::DoNotOptimize(update_stick_slip(n, in, start, out));
    benchmark::DoNotOptimize(out);
  }
  state.counters["slips"] = out.branch == Branch::slip;
}

void BM_Stick1D(benchmark::State& s) { single(s, 1, 0.4); }
void BM_Slip1D(benchmark::State& s) { single(s, 1, 3.0); }
void BM_Stick2D(benchmark::State& s) { single(s, 2, 0.4); }
void BM_Slip2D(benchmark::State& s) { single(s, 2, 3.0); }

// What a solver pays per point with a power law: the two pow() of the law and the 2D update, with
// p changed every call (1e5..1e6 Pa) so that neither can be reused.
void BM_PowerLawAndUpdate2D(benchmark::State& state) {
  double p = 1e5;
  const SlipState start{{1e-8, -2e-8}, 0.0, 0.0, false};
  StickSlipResult out;
  for (auto _ : state) {
    const LawPoint lp = law_at(p);
    const StickSlipInput in{lp, p, {0.8 * lp.delta_l, 0.5 * lp.delta_l}, false};
    benchmark::DoNotOptimize(update_stick_slip(2, in, start, out));
    benchmark::DoNotOptimize(out);
    p = p < 1e6 ? p * 1.01 : 1e5;
  }
}

// 4096 points spread over 1e3..1e7 Pa with increments of -2..2 delta_l: a mix of stick and slip.
void batch(benchmark::State& state, int n) {
  const std::size_t count = 4096;
  std::vector<StickSlipInput> in(count);
  std::vector<SlipState> start(count);
  std::vector<StickSlipResult> out(count);
  std::vector<UpdateStatus> status(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double p = std::pow(10.0, 3.0 + 4.0 * static_cast<double>(i) / count);
    const LawPoint lp = law_at(p);
    const double f = std::sin(0.37 * static_cast<double>(i)) * 2.0;
    in[i] = {lp, p, {f * lp.delta_l, 0.3 * f * lp.delta_l}, false};
    start[i] = {{0.2 * lp.delta_l, -0.1 * lp.delta_l}, 0.0, 0.0, false};
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(update_stick_slip(n, in, start, out, status));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
  std::size_t slips = 0;
  for (const auto& r : out) slips += r.branch == Branch::slip;
  state.counters["slip_fraction"] = static_cast<double>(slips) / count;
}

void BM_Batch4096_1D(benchmark::State& s) { batch(s, 1); }
void BM_Batch4096_2D(benchmark::State& s) { batch(s, 2); }

} // namespace

BENCHMARK(BM_Stick1D);
BENCHMARK(BM_Slip1D);
BENCHMARK(BM_Stick2D);
BENCHMARK(BM_Slip2D);
BENCHMARK(BM_PowerLawAndUpdate2D);
BENCHMARK(BM_Batch4096_1D);
BENCHMARK(BM_Batch4096_2D);

BENCHMARK_MAIN();
