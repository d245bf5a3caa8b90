// Resolution study for the table kind (docs/law-file.md): tables of a power law and of a curved
// synthetic law at 4^3 ... 32^3 nodes, interpolation error at 10^4 random points of the box.
#include "law_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

using namespace law_test;

namespace {

using Fn = double (*)(double, double, double);

double power(double p, double r, double e) { return 6e-2 * std::pow(p, 1.28) * std::pow(r, -1.4) * std::pow(e, -0.5); }

// Local exponents drift across the box: d ln tau/d ln p from 1.45 to 0.76, d ln tau/d ln R_a from
// -1.62 to -1.02, d ln tau/d ln E from -1.80 to -1.13 (with the p_n-E coupling).
double curved(double p, double r, double e) {
  const double u = std::log(p / 1e4), v = std::log(r / 5e-7), w = std::log(e / 1e7);
  return 500.0 * std::exp(1.2 * u - 0.04 * u * u - 1.3 * v + 0.1 * v * v - 1.5 * w + 0.05 * w * w + 0.03 * u * w);
}

struct Errors {
  double median, p95, max;
};

Errors study(Fn f, std::size_t n) {
  const ValidityBox b = header().box;
  TableGrid g{log_spaced(b.p_n.min, b.p_n.max, n), log_spaced(b.R_a.min, b.R_a.max, n),
              log_spaced(b.E.min, b.E.max, n)};
  std::vector<double> t(g.size());
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) t[g.index(i, j, k)] = f(g.p_n[i], g.R_a[j], g.E[k]);
  const Law law(header(), TableLaw(g, t));
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> err;
  for (int m = 0; m < 10000; ++m) {
    const double p = 1e3 * std::pow(1e3, u(rng)), r = 1e-7 * std::pow(20.0, u(rng)), e = 1e6 * std::pow(100.0, u(rng));
    err.push_back(relative(law.evaluate(p, r, e).tau_s, f(p, r, e)));
  }
  std::sort(err.begin(), err.end());
  return {err[err.size() / 2], err[err.size() * 95 / 100], err.back()};
}

} // namespace

TEST(TableResolution, PowerLawIsExactAndCurvedLawConvergesQuadratically) {
  std::printf("| nodes | power law: max rel. error | curved: median | curved: 95th pct | curved: max |\n");
  std::printf("|---|---|---|---|---|\n");
  double previous = 1.0;
  for (std::size_t n : {4u, 8u, 16u, 32u}) {
    const Errors pw = study(power, n), cv = study(curved, n);
    std::printf("| %zu^3 | %.1e | %.2e | %.2e | %.2e |\n", n, pw.max, cv.median, cv.p95, cv.max);
    EXPECT_LT(pw.max, 1e-13) << n;
    EXPECT_LT(cv.max, previous / 3.0) << n; // ~ h^2: halving the step divides the error by ~4
    previous = cv.max;
  }
  // The chosen default keeps the curved law within 1 % everywhere in the box.
  EXPECT_LT(study(curved, default_table_nodes_per_axis).max, 0.01);
}
