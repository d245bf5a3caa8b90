#include "friction_law/model/surface_generation.hpp"

#include "friction_law/model/input_error.hpp"
#include "friction_law/model/surface_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

using friction_law::InputError;
using friction_law::model::analyze_surface;
using friction_law::model::correlation_length;
using friction_law::model::Direction;
using friction_law::model::ExponentialSurfaceSpec;
using friction_law::model::generate_exponential_surface;
using friction_law::model::generate_self_affine_surface;
using friction_law::model::height_statistics;
using friction_law::model::SelfAffineSurfaceSpec;

namespace {

ExponentialSurfaceSpec isotropic(std::uint64_t seed, double beta_over_dx = 8.0) {
  ExponentialSurfaceSpec s;
  s.nx = s.ny = 512;
  s.dx = s.dy = 1e-6;
  s.rq = 0.75e-6;
  s.beta_x = s.beta_y = beta_over_dx * 1e-6;
  s.seed = seed;
  return s;
}

// Tolerances for one 512² surface with β = 8Δx. The number of independent height samples is
// about A/(πβ²/2) ≈ 2600 (the area under R² for the exponential ACF), so the sampling standard
// errors are sqrt(6/2600) ≈ 0.05 for the skewness and sqrt(24/2600) ≈ 0.1 for the kurtosis; the
// tolerances are three of them. Measured over seeds 1–4: |Sk| <= 0.06, |Ku − 3| <= 0.04.
constexpr double skewness_tolerance = 0.15, kurtosis_tolerance = 0.3;

} // namespace

TEST(SurfaceGeneration, ExponentialSurfaceHasExactlyTheRequestedRq) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto h = height_statistics(generate_exponential_surface(isotropic(seed)));
    EXPECT_NEAR(h.rq, 0.75e-6, 1e-12 * 0.75e-6); // rescaled, not merely within 2 %
    EXPECT_NEAR(h.mean, 0.0, 1e-15);
    // Gaussian heights: R_a = sqrt(2/π) R_q; measured within 0.2 % for seeds 1–4.
    EXPECT_NEAR(h.ra / h.rq, std::sqrt(2.0 / std::numbers::pi), 0.01);
  }
}

TEST(SurfaceGeneration, ExponentialHeightsAreGaussian) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const auto h = height_statistics(generate_exponential_surface(isotropic(seed)));
    EXPECT_NEAR(h.skewness, 0.0, skewness_tolerance) << "seed " << seed;
    EXPECT_NEAR(h.kurtosis, 3.0, kurtosis_tolerance) << "seed " << seed;
  }
}

TEST(SurfaceGeneration, AutocorrelationFallsTo1OverEAtBeta) {
  // One surface: the measured 1/e length scatters by about 5 % (ACF standard error ≈ 0.02 at lag β,
  // times the slope e·β); 15 % is three of those. The mean over 4 seeds and both axes is within 5 %.
  double sum = 0.0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const auto m = generate_exponential_surface(isotropic(seed));
    for (Direction d : {Direction::x, Direction::y}) {
      const auto l = correlation_length(m, d);
      ASSERT_TRUE(l.has_value());
      EXPECT_NEAR(*l / 8e-6, 1.0, 0.15) << "seed " << seed;
      sum += *l / 8e-6;
    }
  }
  EXPECT_NEAR(sum / 8.0, 1.0, 0.05);
}

TEST(SurfaceGeneration, AnisotropicSurfaceHasBothCorrelationLengths) {
  auto s = isotropic(5);
  s.beta_x = 16e-6;
  s.beta_y = 4e-6;
  const auto m = generate_exponential_surface(s);
  const double lx = *correlation_length(m, Direction::x), ly = *correlation_length(m, Direction::y);
  EXPECT_NEAR(lx / s.beta_x, 1.0, 0.15);
  EXPECT_NEAR(ly / s.beta_y, 1.0, 0.15);
  EXPECT_GT(lx / ly, 3.0);
  EXPECT_DOUBLE_EQ(*m.metadata_number("beta_x_over_dx"), 16.0);
  EXPECT_DOUBLE_EQ(*m.metadata_number("beta_y_over_dy"), 4.0);
}

TEST(SurfaceGeneration, SameSeedIsBitIdenticalAndDifferentSeedDiffers) {
  auto s = isotropic(77);
  s.nx = 128;
  s.ny = 96;
  const auto a = generate_exponential_surface(s), b = generate_exponential_surface(s);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a.heights()[k], b.heights()[k]) << "k = " << k;
  s.seed = 78;
  const auto c = generate_exponential_surface(s);
  std::size_t same = 0;
  for (std::size_t k = 0; k < a.size(); ++k) same += a.heights()[k] == c.heights()[k];
  EXPECT_LT(same, 10u);
  EXPECT_EQ(a.metadata().at("seed"), "77");
}

TEST(SurfaceGeneration, BandwidthGrowsWithBetaOverSpacing) {
  // The known pitfall: with an exponential ACF, α (and slopes, curvatures) depend on
  // β/Δx. Measured α: 5.0, 8.7, 15.5 for β/Δx = 4, 8, 16.
  const double a4 = analyze_surface(generate_exponential_surface(isotropic(1, 4.0))).moments.alpha;
  const double a16 = analyze_surface(generate_exponential_surface(isotropic(1, 16.0))).moments.alpha;
  EXPECT_GT(a16 / a4, 2.5);
}

TEST(SurfaceGeneration, SelfAffineSurfaceIsReproducibleAndHasRequestedRq) {
  SelfAffineSurfaceSpec s;
  s.nx = s.ny = 256;
  s.rq = 0.4e-6;
  s.lambda_short = 8e-6;
  s.lambda_long = 128e-6;
  const auto a = generate_self_affine_surface(s), b = generate_self_affine_surface(s);
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a.heights()[k], b.heights()[k]);
  const auto h = height_statistics(a);
  EXPECT_NEAR(h.rq, 0.4e-6, 1e-12 * 0.4e-6);
  EXPECT_NEAR(h.skewness, 0.0, 0.3); // few long-wavelength modes carry most of the variance here
  EXPECT_DOUBLE_EQ(*a.metadata_number("lambda_short_over_dx"), 8.0);
  EXPECT_DOUBLE_EQ(*a.metadata_number("lambda_long_over_dx"), 128.0);
  EXPECT_EQ(a.metadata().at("generator"), "self-affine");
}

TEST(SurfaceGeneration, SelfAffineHurstExponentSetsTheSlopeToHeightRatio) {
  // With the cut-offs fixed, a rougher (smaller H) spectrum puts more variance at short
  // wavelengths, so m2/m0 must grow as H falls.
  SelfAffineSurfaceSpec s;
  s.nx = s.ny = 256;
  s.lambda_short = 4e-6;
  s.lambda_long = 128e-6;
  s.hurst = 0.9;
  const auto smooth = analyze_surface(generate_self_affine_surface(s)).moments;
  s.hurst = 0.3;
  const auto rough = analyze_surface(generate_self_affine_surface(s)).moments;
  EXPECT_GT(rough.m2 / rough.m0, 2.0 * smooth.m2 / smooth.m0);
}

TEST(SurfaceGeneration, InvalidSpecificationsNameTheParameter) {
  auto s = isotropic(1);
  s.rq = -1e-6;
  EXPECT_THROW(generate_exponential_surface(s), InputError);
  s = isotropic(1);
  s.beta_x = 300e-6; // > nx·dx/2
  try {
    generate_exponential_surface(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.parameter(), "beta_x");
  }
  s = isotropic(1);
  s.nx = 1;
  EXPECT_THROW(generate_exponential_surface(s), InputError);
  SelfAffineSurfaceSpec a;
  a.lambda_short = 1.5e-6; // below Nyquist (2Δx)
  EXPECT_THROW(generate_self_affine_surface(a), InputError);
  a = SelfAffineSurfaceSpec{};
  a.lambda_long = a.lambda_short;
  EXPECT_THROW(generate_self_affine_surface(a), InputError);
  a = SelfAffineSurfaceSpec{};
  a.hurst = 1.5;
  EXPECT_THROW(generate_self_affine_surface(a), InputError);
}

TEST(SurfaceGeneration, ConcurrentGenerationMatchesSerial) {
  // FFTW plan creation is guarded by a mutex; executing plans concurrently is safe.
  auto s = isotropic(9);
  s.nx = s.ny = 128;
  const auto serial = generate_exponential_surface(s);
  std::vector<friction_law::model::HeightMap> results(4, serial);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < results.size(); ++t)
    threads.emplace_back([&, t] { results[t] = generate_exponential_surface(s); });
  for (auto& t : threads) t.join();
  for (const auto& r : results)
    for (std::size_t k = 0; k < r.size(); ++k) ASSERT_EQ(r.heights()[k], serial.heights()[k]);
}
