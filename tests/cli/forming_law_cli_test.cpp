// The shipped forming-pressure laws (friction_law/laws/forming_bem_*.json) against a refit of the
// committed sweep rows they were made from, by the command that made them (docs/validation.md, "A law
// for forming pressures"): a change to the fit, the table builder or either file fails here.
#include "run_tool.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

const std::string laws = LAWS_DIR;
const std::string rows = std::string(SOURCE_DIR) + "/friction_law/sweeps/forming_bem.results.csv";

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The shipped files' recipe (docs/validation.md), written to temporary files.
struct Refit {
  nlohmann::json power, table;
};

Refit refit() {
  const std::string stem = "/tmp/forming_law_cli_test_" + std::to_string(::getpid());
  const ToolResult r = run_tool("fit --results " + rows + " --drop-invalid --box-from tau_s --output " + stem +
                                "_power.json --table-output " + stem + "_table.json --json");
  EXPECT_EQ(r.status, 0) << r.err;
  Refit f{read_json(stem + "_power.json"), read_json(stem + "_table.json")};
  std::remove((stem + "_power.json").c_str());
  std::remove((stem + "_table.json").c_str());
  return f;
}

void expect_same_term(const nlohmann::json& shipped, const nlohmann::json& fitted) {
  EXPECT_NEAR(shipped["coefficient"].get<double>() / fitted["coefficient"].get<double>(), 1.0, 1e-9);
  for (const char* v : {"p_n", "R_a", "E"})
    EXPECT_NEAR(shipped["exponents"][v].get<double>(), fitted["exponents"][v].get<double>(), 1e-9) << v;
}

void expect_same_values(const nlohmann::json& shipped, const nlohmann::json& fitted) {
  ASSERT_EQ(shipped.size(), fitted.size());
  for (std::size_t i = 0; i < shipped.size(); ++i)
    EXPECT_NEAR(shipped[i].get<double>() / fitted[i].get<double>(), 1.0, 1e-12) << i;
}

} // namespace

TEST(FormingLaw, ShippedLawsAreTheFitOfTheCommittedRows) {
  const auto power = read_json(laws + "/forming_bem.json"), table = read_json(laws + "/forming_bem_table.json");
  const auto f = refit();
  expect_same_term(power["tau_s"], f.power["tau_s"]);
  expect_same_term(power["delta_l"], f.power["delta_l"]);
  EXPECT_EQ(power["box"], f.power["box"]);
  EXPECT_EQ(power["fit"]["delta_l"]["valid_box"], f.power["fit"]["delta_l"]["valid_box"]);
  EXPECT_EQ(table["grid"], f.table["grid"]);
  expect_same_values(table["tau_s"], f.table["tau_s"]);
  expect_same_values(table["delta_l"], f.table["delta_l"]);
  EXPECT_EQ(table["fit"], f.table["fit"]);
  // The box is the whole forming box: F_s is valid over all of it, δ_l over less.
  EXPECT_EQ(power["box"]["p_n"]["min"].get<double>(), 1e4);
  EXPECT_EQ(power["box"]["p_n"]["max"].get<double>(), 1e8);
  EXPECT_LT(power["fit"]["delta_l"]["valid_box"]["p_n"]["max"].get<double>(), 1e8);
  // Full contact at 1e8 Pa on the smooth, soft corner: τ_s is the layer's viscous strength
  // c η2/(2h) (docs/theory/full-contact.md) for the sweep's c = 5e-8 m/s, η2 = 1e6 Pa s, h = 3e-7 m.
  EXPECT_NEAR(table["tau_s"][8].get<double>() / (5e-8 * 1e6 / (2.0 * 3e-7)), 1.0, 0.005);
}

// Both tiers through eval: μ_s falls from 1e4 to 1e8 Pa (τ_s saturates in full contact,
// docs/theory/full-contact.md), both points lie in the law's box, and δ_l at 1e8 Pa is flagged.
TEST(FormingLaw, EvalMuFallsInFullContactAndFlagsDeltaOutsideItsBox) {
  for (const char* file : {"forming_bem.json", "forming_bem_table.json"}) {
    const ToolResult lo = run_tool("eval --json --law " + laws + "/" + file + " --p 1e4 --Ra 0.5e-6 --E 13.5e6");
    const ToolResult hi = run_tool("eval --json --law " + laws + "/" + file + " --p 1e8 --Ra 0.5e-6 --E 13.5e6");
    ASSERT_EQ(lo.status, 0) << lo.err;
    ASSERT_EQ(hi.status, 0) << hi.err;
    const auto a = nlohmann::json::parse(lo.out), b = nlohmann::json::parse(hi.out);
    EXPECT_TRUE(a["in_range"].get<bool>()) << file;
    EXPECT_TRUE(a["delta_l_in_range"].get<bool>()) << file;
    EXPECT_TRUE(b["in_range"].get<bool>()) << file;
    EXPECT_FALSE(b["delta_l_in_range"].get<bool>()) << file;
    EXPECT_LT(b["mu_s"].get<double>(), a["mu_s"].get<double>()) << file;
  }
}
