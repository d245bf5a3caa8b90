#include "law_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <random>

using namespace law_test;
using nlohmann::json;

namespace {

std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() / ("law_file_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

void expect_same_evaluation(const Law& a, const Law& b) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    // Inside and outside the box, so the policy and regularisation also round-trip.
    const double p = 1e1 * std::pow(1e6, u(rng)), r = 5e-8 * std::pow(100.0, u(rng)), e = 5e5 * std::pow(1e3, u(rng));
    const Evaluation x = a.evaluate(p, r, e), y = b.evaluate(p, r, e);
    ASSERT_EQ(x.status, y.status);
    ASSERT_EQ(x.tau_s, y.tau_s);
    ASSERT_EQ(x.mu_s, y.mu_s);
    ASSERT_EQ(x.delta_l, y.delta_l);
    ASSERT_EQ(x.dmu_dp, y.dmu_dp);
    ASSERT_EQ(x.ddelta_dp, y.ddelta_dp);
  }
}

Law table_law() {
  TableGrid g{log_spaced(1e3, 1e6, 4), {1e-7, 2e-6}, {1e6, 1e8}};
  std::vector<double> t(g.size()), d(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    t[i] = 0.1 + 0.37 * static_cast<double>(i * i);
    d[i] = 1e-7 * (1.0 + 0.1 / 3.0 * static_cast<double>(i));
  }
  LawHeader h = header(OutOfRangePolicy::extrapolate);
  h.p_n_regularisation = 7.0;
  h.fit_json = R"({"r2":0.987,"rms_relative":0.031})";
  h.provenance_json = R"({"model":"statistical","seeds":[1,2,3],"tool_version":"0.1.0"})";
  return Law(h, TableLaw(g, t, d));
}

// A valid power-law document to break one field at a time.
json valid_doc() { return json::parse(general_power_law().to_json()); }

std::string error_of(const json& doc) {
  try {
    Law::from_string(doc.dump(), "law file 'x.json'");
  } catch (const LawError& e) {
    return e.what();
  }
  return "(accepted)";
}

} // namespace

TEST(LawFile, EveryKindRoundTripsThroughAFile) {
  const auto dir = temp_dir();
  const Law laws[] = {Law(header(), CoulombLaw(0.3, 1e-6)), general_power_law(OutOfRangePolicy::error), table_law()};
  for (const Law& law : laws) {
    const auto path = dir / "law.json";
    law.write_file(path);
    const Law back = Law::from_file(path);
    EXPECT_EQ(back.kind(), law.kind());
    EXPECT_EQ(back.to_json(), law.to_json());
    EXPECT_EQ(back.default_policy(), law.default_policy());
    EXPECT_EQ(back.regularisation_pressure(), law.regularisation_pressure());
    expect_same_evaluation(law, back);
  }
  // Only the target is left: the temporary file was renamed.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& f : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
  std::filesystem::remove_all(dir);
}

TEST(LawFile, FreeFormFitAndProvenanceSurviveVerbatim) {
  const Law back = Law::from_string(table_law().to_json());
  EXPECT_EQ(json::parse(back.header().fit_json)["r2"], 0.987);
  EXPECT_EQ(json::parse(back.header().provenance_json)["seeds"].size(), 3u);
}

TEST(LawFile, MalformedFilesNameTheField) {
  const auto broken = [](auto edit) {
    json d = valid_doc();
    edit(d);
    return error_of(d);
  };
  const auto contains = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  std::string m;
  m = broken([](json& d) { d["box"]["p_n"]["max"] = 10.0; });
  EXPECT_TRUE(contains(m, "law file 'x.json': field 'box.p_n.max' must be a number >= box.p_n.min (got 10)")) << m;
  m = broken([](json& d) { d["box"]["R_a"].erase("min"); });
  EXPECT_TRUE(contains(m, "field 'box.R_a.min' is missing")) << m;
  m = broken([](json& d) { d["kind"] = "spline"; });
  EXPECT_TRUE(contains(m, "field 'kind' must be one of coulomb, power-law, table (got 'spline')")) << m;
  m = broken([](json& d) { d["version"] = 2; });
  EXPECT_TRUE(contains(m, "field 'version' must be 1")) << m;
  m = broken([](json& d) { d["schema"] = "other"; });
  EXPECT_TRUE(contains(m, "field 'schema'")) << m;
  m = broken([](json& d) { d["tau_s"]["exponents"]["p_n"] = "1.28"; });
  EXPECT_TRUE(contains(m, "field 'tau_s.exponents.p_n' must be a number")) << m;
  m = broken([](json& d) { d["tau_s"]["coefficient"] = 0.0; });
  EXPECT_TRUE(contains(m, "field 'tau_s.coefficient' must be a finite number > 0 (got 0)")) << m;
  m = broken([](json& d) { d["tau_s"]["exponent"] = 1.0; });
  EXPECT_TRUE(contains(m, "field 'tau_s.exponent' is not part of the schema")) << m;
  m = broken([](json& d) { d["mu_s"] = 0.3; });
  EXPECT_TRUE(contains(m, "field 'mu_s' is not part of the schema for kind 'power-law'")) << m;
  m = broken([](json& d) { d["out_of_range"] = "wrap"; });
  EXPECT_TRUE(contains(m, "field 'out_of_range' must be one of clamp, extrapolate, error")) << m;
  m = broken([](json& d) { d["provenance"] = "me"; });
  EXPECT_TRUE(contains(m, "field 'provenance' must be a JSON object")) << m;
  m = broken([](json& d) { d["p_n_regularisation"] = 1e4; });
  EXPECT_TRUE(contains(m, "field 'p_n_regularisation'")) << m;
}

TEST(LawFile, MalformedTablesNameTheField) {
  json d = json::parse(table_law().to_json());
  json bad = d;
  bad["grid"]["p_n"][2] = 1.0;
  EXPECT_NE(error_of(bad).find("field 'grid.p_n[2]' must be > grid.p_n[1] (grid nodes strictly increasing) (got 1)"),
            std::string::npos)
      << error_of(bad);
  bad = d;
  bad["tau_s"].erase(bad["tau_s"].size() - 1);
  EXPECT_NE(error_of(bad).find("field 'tau_s' has 15 values; the grid needs 16"), std::string::npos) << error_of(bad);
  bad = d;
  bad["delta_l"][3] = -1.0;
  EXPECT_NE(error_of(bad).find("field 'delta_l[3]' must be a finite number > 0"), std::string::npos) << error_of(bad);
  bad = d;
  bad["grid"]["E"] = 5;
  EXPECT_NE(error_of(bad).find("field 'grid.E' must be an array of numbers"), std::string::npos) << error_of(bad);
}

TEST(LawFile, NonFiniteNumbersAndBrokenJsonAreRefused) {
  // JSON has no NaN or inf; an overflowing literal is refused by the parser.
  std::string text = valid_doc().dump();
  const auto at = text.find("\"coefficient\":") + 14;
  text.replace(at, text.find(',', at) - at, "1e999");
  std::string m;
  try {
    Law::from_string(text, "law file 'x.json'");
  } catch (const LawError& e) {
    m = e.what();
  }
  EXPECT_NE(m.find("law file 'x.json': not valid JSON"), std::string::npos) << m;
  EXPECT_NE(m.find("1e999"), std::string::npos) << m;
  EXPECT_THROW(Law::from_string("{\"schema\": "), LawError);
  EXPECT_THROW(Law::from_string("[1, 2]"), LawError);
}

TEST(LawFile, MissingFileIsNamed) {
  try {
    Law::from_file("/no/such/law.json");
    FAIL();
  } catch (const LawError& e) {
    EXPECT_NE(std::string(e.what()).find("law file '/no/such/law.json': cannot be read"), std::string::npos);
  }
}
