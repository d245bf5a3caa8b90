// friction-law wlf, run as a user would.
#include "cli_helpers.hpp"

#include <cmath>

using cli_test::expect_bad_input;
using cli_test::run_json;

TEST(WlfCli, JsonHasTheShiftAndFlags) {
  const auto j = run_json("wlf --T 327.65 --T0 293.15 --material pu95");
  for (const char* key : {"log10_aT", "log10_aT0", "Q", "shift_factor", "T_in_validity_range"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["log10_aT0"].get<double>(), -1.173761, 1e-6); // eq. 3.4, T0 = 20 °C, Tr = 4.5 °C
  EXPECT_NEAR(j["shift_factor"].get<double>(), std::pow(10.0, j["Q"].get<double>()), 1e-12);
  EXPECT_LT(j["Q"].get<double>(), 0.0);               // hotter than the test: faster
  EXPECT_FALSE(j["T_in_validity_range"].get<bool>()); // 54.5 °C = Tg + 100: the open bound
  EXPECT_TRUE(j.contains("warnings"));
}

TEST(WlfCli, ExplicitReferenceAndDefaultTg) {
  const auto j = run_json("wlf --T 277.65 --T0 293.15 --Tr 277.65");
  EXPECT_DOUBLE_EQ(j["log10_aT"].get<double>(), 0.0);
  EXPECT_NEAR(j["Tg"].get<double>(), 227.65, 1e-9); // Tr − 50 K
  EXPECT_TRUE(j["T_in_validity_range"].get<bool>());
  EXPECT_FALSE(j.contains("warnings"));
}

TEST(WlfCli, BadInputExitsWithTwo) {
  expect_bad_input("wlf --T 300 --T0 293.15", "--Tr is required");
  expect_bad_input("wlf --T -3 --T0 293.15 --Tr 277.65", "--T = -3: valid range is finite and > 0");
  expect_bad_input("wlf --T 150 --T0 293.15 --Tr 277.65", "> Tr - C2 = 176.15 K");
  expect_bad_input("wlf --T 300 --T0 293.15 --material pu70", "valid values are none|pu80|pu90|pu95");
}
