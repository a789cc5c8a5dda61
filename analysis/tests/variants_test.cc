// Sweep variants in the analysis: groups per planner and variant in the sweep file's order,
// comparisons within a variant and across the variants of one planner (never both differing),
// the variant column of the tidy CSVs, the manifest's grid keys, the baseline, the report.
#include <gtest/gtest.h>

#include <filesystem>

#include "ooe/analysis/analyze.h"
#include "ooe/analysis/io.h"
#include "ooe/analysis/regress.h"
#include "ooe/analysis/report.h"
#include "ooe/analysis/tests/fixtures.h"

namespace ooe::analysis {
namespace {

// ours finds both objects 300 s sooner with variant "b3000" than with "b0"; aeos is the same in
// both. 8 seeds each; the manifest lists b3000 first.
std::unique_ptr<Analysis> ablation(const testing::TempDir& dir) {
  nlohmann::json grid = nlohmann::json::array();
  for (const std::string v : {"b3000", "b0"}) {
    for (const std::string p : {"aeos", "ours"}) {
      for (int i = 0; i < 8; ++i) {
        const double t0 = p == "ours" && v == "b3000" ? 30.0 : 330.0;
        auto j = testing::trialJson(p, i, "completed", {t0 + 10.0 * i, t0 + 60 + 10.0 * i}, 900);
        j["variant"] = v;
        testing::writeTrial(dir.path(), j);
        grid.push_back("tiny/" + v + "/" + p + "/" + std::to_string(i));
      }
    }
  }
  nlohmann::json manifest = {
      {"format", "ooe.manifest/1"},
      {"sweep",
       {{"variants",
         {{{"name", "b3000"}, {"overrides_yaml", "{planner: {object_gain_factor: 3000}}"}},
          {{"name", "b0"}, {"overrides_yaml", "{planner: {object_gain_factor: 0}}"}}}}}},
      {"grid", grid}};
  testing::writeText(dir.path() / "manifest.json", manifest.dump());
  return analyzeDir(dir.str(), {.from_checkpoints = false});
}

TEST(Variants, GroupsInSweepOrderAndComparisonsWithinAVariantOrAPlanner) {
  testing::TempDir dir("variants");
  const auto a = ablation(dir);
  EXPECT_EQ(a->planned, 32);
  EXPECT_TRUE(a->missing.empty());  // The grid's variant keys match the trial folders.
  ASSERT_EQ(a->stats.size(), 1u);
  const ScenarioStats& s = a->stats[0];
  ASSERT_EQ(s.planners.size(), 4u);
  EXPECT_EQ(s.planners[0].label(), "aeos [b3000]");  // The manifest's order, not b0 first.
  EXPECT_EQ(s.planners[1].label(), "ours [b3000]");
  EXPECT_EQ(s.planners[2].label(), "aeos [b0]");
  EXPECT_EQ(s.planners[3].label(), "ours [b0]");
  // 2 within-variant pairs + 2 within-planner pairs, k = 1, 2; nothing across both.
  ASSERT_EQ(s.comparisons.size(), 8u);
  bool ours_across = false;
  for (const auto& c : s.comparisons) {
    EXPECT_TRUE(c.planner_a == c.planner_b || c.variant_a == c.variant_b)
        << c.label_a << " vs " << c.label_b;
    if (c.planner_a == "ours" && c.planner_b == "ours") {
      ours_across = true;
      EXPECT_EQ(c.variant_a, "b3000");
      EXPECT_EQ(c.variant_b, "b0");
      EXPECT_DOUBLE_EQ(c.test.cliffs_delta, -1.0);  // b3000 always sooner.
      EXPECT_LT(c.test.p, 0.001);                   // Exact test, disjoint samples of 8.
      // Paired by seed: all 8 differences -300 s, tied: normal approximation, W- = 36.
      ASSERT_TRUE(c.paired.has_value());
      EXPECT_EQ(c.paired->pairs, 8);
      EXPECT_DOUBLE_EQ(c.paired->w_plus, 0.0);
      EXPECT_DOUBLE_EQ(c.paired->w_minus, 36.0);
      EXPECT_LT(c.paired->p, 0.02);
    }
    if (c.planner_a != c.planner_b) {
      EXPECT_FALSE(c.paired.has_value());  // Two planners: different random streams, unpaired.
    }
    if (c.planner_a == "aeos" && c.planner_b == "aeos") {
      EXPECT_DOUBLE_EQ(c.test.p, 1.0);
    }
  }
  EXPECT_TRUE(ours_across);
  const std::string csv = summaryCsv(*a);
  EXPECT_NE(csv.find("\ntiny,b3000,ours,0,completed,person_0,person,true,30,900,"),
            std::string::npos);
  EXPECT_NE(timeToKCsv(*a).find("\ntiny,b0,ours,7,2,460,false,\n"), std::string::npos);
  const auto stats = statsToJson(a->stats, nlohmann::json::object());
  EXPECT_EQ(stats["scenarios"][0]["planners"][3]["variant"], "b0");
  EXPECT_EQ(stats["scenarios"][0]["comparisons"][0]["variant_a"], "b3000");
}

TEST(Variants, BaselineAndRegressionMatchPlannerAndVariant) {
  testing::TempDir dir("variants_base");
  const auto a = ablation(dir);
  const auto baseline = makeBaseline(*a, {{"version", "test"}});
  EXPECT_EQ(baseline["scenarios"][0]["planners"][1]["variant"], "b3000");
  const auto same = compareToBaseline(*a, baseline, {});
  EXPECT_EQ(same.rows.size(), 8u);
  EXPECT_TRUE(same.notes.empty());
  EXPECT_FALSE(same.anyWorse());
  // A baseline whose ours [b3000] was as slow as ours [b0]: the b3000 group got better, not worse;
  // swapping the two variants' names makes b0 look worse.
  auto swapped = baseline;
  for (auto& p : swapped["scenarios"][0]["planners"]) {
    p["variant"] = p["variant"] == "b0" ? "b3000" : "b0";
  }
  const auto r = compareToBaseline(*a, swapped, {});
  ASSERT_TRUE(r.anyWorse());
  for (const auto& row : r.rows) {
    EXPECT_EQ(row.worse, row.planner == "ours" && row.variant == "b0") << row.variant;
  }
}

TEST(Variants, ReportHasFiguresPerVariantAndPerPlannerAcrossVariants) {
  testing::TempDir dir("variants_report");
  const auto a = ablation(dir);
  const std::string out = (dir.path() / "report").string();
  const ReportFiles files = writeReport(*a, {{"version", "test"}}, out);
  for (const std::string f :
       {"tiny_b3000_time_to_find.png", "tiny_b0_found_fraction.svg",
        "tiny_ours_variants_time_to_find.pdf", "tiny_aeos_variants_time_to_find.png"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / f)) << f;
  }
  const std::string html = readFile(files.index_html);
  EXPECT_NE(html.find("<h3>Variant b3000</h3>"), std::string::npos);
  EXPECT_NE(html.find("<h3>Planner ours across variants</h3>"), std::string::npos);
  EXPECT_NE(html.find("ours [b0]"), std::string::npos);  // Tables name planner and variant.
}

}  // namespace
}  // namespace ooe::analysis
