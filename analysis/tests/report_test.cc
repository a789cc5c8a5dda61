#include "ooe/analysis/report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "ooe/analysis/io.h"
#include "ooe/analysis/tests/fixtures.h"

namespace ooe::analysis {
namespace {

// Width and height from a PNG's IHDR chunk (bytes 16..23, big endian).
std::pair<int, int> pngSize(const std::string& path) {
  const std::string b = readFile(path);
  EXPECT_GE(b.size(), 24u);
  EXPECT_EQ(b.substr(1, 3), "PNG");
  EXPECT_EQ(b.substr(12, 4), "IHDR");
  auto be32 = [&](size_t o) {
    return (static_cast<unsigned char>(b[o]) << 24) | (static_cast<unsigned char>(b[o + 1]) << 16) |
           (static_cast<unsigned char>(b[o + 2]) << 8) | static_cast<unsigned char>(b[o + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

TEST(Report, Base64KnownVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // ours: finds both objects early; aeos: late or never; one failed aeos trial.
    testing::writeTrial(dir_.path(), testing::trialJson("ours", 1, "completed", {30.0, 60.0}));
    testing::writeTrial(dir_.path(), testing::trialJson("ours", 2, "completed", {60.0, 90.0}));
    testing::writeTrial(dir_.path(), testing::trialJson("ours", 3, "collided", {30.0, {}}));
    testing::writeTrial(dir_.path(), testing::trialJson("aeos", 1, "completed", {150.0, 270.0}));
    testing::writeTrial(dir_.path(), testing::trialJson("aeos", 2, "completed", {210.0, {}}));
    testing::writeTrial(dir_.path(), testing::trialJson("aeos", 3, "failed", {}));
    nlohmann::json manifest = {{"provenance", {{"git_hash", "feedbeef"}, {"host", "sweephost"}}}};
    testing::writeText(dir_.path() / "manifest.json", manifest.dump());
  }
  testing::TempDir dir_{"report"};
};

TEST_F(ReportTest, HtmlReferencesOnlyExistingFilesAndPngHasExpectedSize) {
  const auto a = analyzeDir(dir_.str(), {.from_checkpoints = false});
  ReportOptions opt;
  opt.figure = {.width_pt = 400, .height_pt = 300, .png_scale = 1.5};
  const std::string out = (dir_.path() / "report").string();
  const auto files = writeReport(*a, {{"version", "test"}}, out, opt);
  const std::string html = readFile(files.index_html);

  // Every href / src that is not an inline data URI names an existing file; no scripts.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // (Plain scanning: std::regex recurses per character and overflows on megabytes of base64.)
  int refs = 0, inline_images = 0;
  for (const std::string attr : {"href=\"", "src=\""}) {
    for (size_t pos = html.find(attr); pos != std::string::npos; pos = html.find(attr, pos + 1)) {
      const size_t start = pos + attr.size();
      const std::string ref = html.substr(start, html.find('"', start) - start);
      if (ref.rfind("data:image/png;base64,", 0) == 0) {
        ++inline_images;
        continue;
      }
      ++refs;
      EXPECT_EQ(ref.find("://"), std::string::npos) << "external reference " << ref;
      EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / ref)) << ref;
    }
  }
  EXPECT_EQ(inline_images, 3);  // Box plot, found fraction, top view.
  EXPECT_EQ(refs, 9);           // PNG, SVG and PDF of each.

  // The inline image is exactly the PNG file.
  const std::string png = out + "/tiny_time_to_find.png";
  EXPECT_NE(html.find("data:image/png;base64," + base64(readFile(png))), std::string::npos);
  EXPECT_EQ(pngSize(png), std::make_pair(600, 450));
  // 900 pt wide x 2; as tall as its panels need, never more than 520 pt.
  const auto top = pngSize(out + "/tiny_top_view.png");
  EXPECT_EQ(top.first, 1800);
  EXPECT_LE(top.second, 1040);
  EXPECT_EQ(readFile(out + "/tiny_time_to_find.pdf").substr(0, 5), "%PDF-");
  EXPECT_NE(readFile(out + "/tiny_time_to_find.svg").find("<svg"), std::string::npos);

  // How the runs ended: ours 2 completed + 1 collided, aeos 2 completed + 1 failed.
  EXPECT_NE(html.find("<h3>How the runs ended</h3>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td class=\"l\">ours</td><td>3</td><td>2</td><td>0</td><td>1</td>"
                      "<td>0</td><td>2</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td class=\"l\">aeos</td><td>3</td><td>2</td><td>0</td><td>0</td>"
                      "<td>1</td><td>1</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("found all 2</th>"), std::string::npos);  // The scenario's 2 objects.
  // Statistics table, failed trial and provenance are in the page.
  EXPECT_NE(html.find("Mann&ndash;Whitney"), std::string::npos);
  EXPECT_NE(html.find("feedbeef"), std::string::npos);
  EXPECT_NE(html.find("aeos/3/trial.json"), std::string::npos);
  for (const auto& f : files.files) EXPECT_TRUE(std::filesystem::exists(f)) << f;
  // No temp files left behind.
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
}

// An incomplete folder says so at the top of the report, before any figure.
TEST_F(ReportTest, MissingPlannedTrialsAreNamedAtTheTop) {
  nlohmann::json manifest = {{"grid",
                              {"tiny/ours/1", "tiny/ours/2", "tiny/ours/3", "tiny/ours/4",
                               "tiny/aeos/1", "tiny/aeos/2", "tiny/aeos/3"}}};
  testing::writeText(dir_.path() / "manifest.json", manifest.dump());
  const auto a = analyzeDir(dir_.str(), {.from_checkpoints = false});
  const std::string out = (dir_.path() / "report_missing").string();
  const std::string html = readFile(writeReport(*a, {{"version", "test"}}, out, {}).index_html);
  const size_t warn = html.find("Incomplete: 1 of 7 planned trials are missing");
  ASSERT_NE(warn, std::string::npos);
  EXPECT_LT(warn, html.find("<figure"));
  EXPECT_NE(html.find("tiny/ours/4"), std::string::npos);
}

TEST_F(ReportTest, FastestRunIsMostFoundThenEarliest) {
  const auto a = analyzeDir(dir_.str(), {.from_checkpoints = false});
  const auto& st = a->stats.at(0);
  ASSERT_EQ(st.planners.size(), 2u);
  const auto& aeos = st.planners[0];
  const auto& ours = st.planners[1];
  EXPECT_EQ(aeos.planner, "aeos");
  // ours: seed 1 found both by 60 s (seed 2 by 90 s, seed 3 only one).
  EXPECT_EQ(ours.seeds.at(static_cast<size_t>(fastestRun(ours))), 1);
  // aeos: seed 1 found both (seed 2 one); the failed seed 3 is not a run.
  EXPECT_EQ(aeos.runs.size(), 2u);
  EXPECT_EQ(aeos.seeds.at(static_cast<size_t>(fastestRun(aeos))), 1);
}

}  // namespace
}  // namespace ooe::analysis
