// Cost of analysing (and generating) a 1024² height map: roughness, nine-point summits, spectral
// moments and the two 1/e correlation lengths. Results: docs/performance-surfaces.md.
#include "friction_law/model/surface_analysis.hpp"
#include "friction_law/model/surface_generation.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace friction_law::model;

const HeightMap& surface_1024() {
  static const HeightMap map = [] {
    ExponentialSurfaceSpec s;
    s.nx = s.ny = 1024;
    s.beta_x = s.beta_y = 8e-6; // β/Δx = 8
    return generate_exponential_surface(s);
  }();
  return map;
}

void BM_AnalyzeSurface1024(benchmark::State& state) {
  const HeightMap& map = surface_1024();
  for (auto _ : state) benchmark::DoNotOptimize(analyze_surface(map));
}
BENCHMARK(BM_AnalyzeSurface1024)->Unit(benchmark::kMillisecond);

void BM_SummitStatistics1024(benchmark::State& state) {
  const HeightMap& map = surface_1024();
  for (auto _ : state) benchmark::DoNotOptimize(summit_statistics(map));
}
BENCHMARK(BM_SummitStatistics1024)->Unit(benchmark::kMillisecond);

void BM_SpectralMoments1024(benchmark::State& state) {
  const HeightMap& map = surface_1024();
  for (auto _ : state) benchmark::DoNotOptimize(spectral_moments(map));
}
BENCHMARK(BM_SpectralMoments1024)->Unit(benchmark::kMillisecond);

void BM_CorrelationLengths1024(benchmark::State& state) {
  const HeightMap& map = surface_1024();
  for (auto _ : state) {
    benchmark::DoNotOptimize(correlation_length(map, Direction::x));
    benchmark::DoNotOptimize(correlation_length(map, Direction::y));
  }
}
BENCHMARK(BM_CorrelationLengths1024)->Unit(benchmark::kMillisecond);

void BM_GenerateExponential1024(benchmark::State& state) {
  ExponentialSurfaceSpec s;
  s.nx = s.ny = 1024;
  s.beta_x = s.beta_y = 8e-6;
  for (auto _ : state) benchmark::DoNotOptimize(generate_exponential_surface(s));
}
BENCHMARK(BM_GenerateExponential1024)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
