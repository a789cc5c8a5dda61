#include "ooe/common/params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ooe/common/config.h"

namespace ooe {
namespace {

Params example() {
  Params p;
  p.addDouble("radius_m", 1.5, "hop radius [m]", 0.1, 10.0)
      .addInt("samples", 200, "points per step", 1, 1000)
      .addBool("verbose", false, "print steps")
      .addString("mode", "first", "first | best")
      .addDoubles("offset_m", {0, 0, 1}, "offset x, y, z [m]", 3);
  return p;
}

// Records what visit() hands a Config visitor.
struct Recorder {
  std::vector<std::string> lines;
  void operator()(const char* n, double& x, const char* c) { add(n, std::to_string(x), c); }
  void operator()(const char* n, int& x, const char* c) { add(n, std::to_string(x), c); }
  void operator()(const char* n, bool& x, const char* c) { add(n, x ? "true" : "false", c); }
  void operator()(const char* n, std::string& x, const char* c) { add(n, x, c); }
  void operator()(const char* n, std::vector<double>& x, const char* c) {
    add(n, std::to_string(x.size()) + " numbers", c);
  }
  void add(const char* n, const std::string& v, const char* c) {
    lines.push_back(std::string(n) + "=" + v + " # " + c);
  }
};

TEST(Params, DeclaresReadsAndVisitsInOrder) {
  Params p = example();
  EXPECT_DOUBLE_EQ(p.getDouble("radius_m"), 1.5);
  EXPECT_EQ(p.getInt("samples"), 200);
  EXPECT_FALSE(p.getBool("verbose"));
  EXPECT_EQ(p.getString("mode"), "first");
  EXPECT_EQ(p.getDoubles("offset_m"), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(p.names(),
            (std::vector<std::string>{"radius_m", "samples", "verbose", "mode", "offset_m"}));
  Recorder r;
  p.visit(r);
  ASSERT_EQ(r.lines.size(), 5u);
  EXPECT_EQ(r.lines[0], "radius_m=1.500000 # hop radius [m]");
  EXPECT_EQ(r.lines[4], "offset_m=3 numbers # offset x, y, z [m]");
  EXPECT_EQ(configKeys(p), p.names());
  std::string why;
  EXPECT_TRUE(p.isValid(&why)) << why;
}

TEST(Params, RangesAndChecksNameTheField) {
  std::string why;
  Params p = example();
  p.set("radius_m", 12.0);
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why, "radius_m: must be in [0.1, 10]");
  p.set("radius_m", std::numeric_limits<double>::infinity());
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why, "radius_m: must be finite");
  p = example();
  p.set("samples", 0);
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why, "samples: must be in [1, 1000]");
  p = example();
  p.set("offset_m", std::vector<double>{1, 2});
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why, "offset_m: must be 3 numbers");
  p = example();
  p.addCheck([](const Params& q, std::string* w) {
    if (q.getString("mode") == "first" || q.getString("mode") == "best") return true;
    return invalid(w, "mode", "must be first or best");
  });
  EXPECT_TRUE(p.isValid(&why)) << why;
  p.set("mode", std::string("last"));
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why, "mode: must be first or best");

  ParamSections sections{{"a_planner", example()}, {"b_planner", p}};
  EXPECT_FALSE(sectionsValid(sections, &why));
  EXPECT_EQ(why, "b_planner.mode: must be first or best");
}

TEST(Params, MisuseIsAnErrorNamingTheParameter) {
  Params p = example();
  EXPECT_THROW(p.addDouble("radius_m", 1, "again"), std::invalid_argument);
  EXPECT_THROW(p.addDouble("Radius", 1, "upper case"), std::invalid_argument);
  EXPECT_THROW(p.addDouble("", 1, "empty"), std::invalid_argument);
  EXPECT_THROW(p.addDouble("x_m", 1, "min > max", 2, 1), std::invalid_argument);
  try {
    p.getInt("radius_m");
    FAIL() << "a double read as int";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "parameter 'radius_m' is a double, not a int");
  }
  EXPECT_THROW(p.getDouble("nope"), std::logic_error);
  EXPECT_THROW(p.set("samples", 1.0), std::logic_error);  // Declared int.

  EXPECT_NO_THROW(checkComponentName("planner", "random_hop", {"v_max_m_s"}));
  EXPECT_THROW(checkComponentName("planner", "v_max_m_s", {"v_max_m_s"}), std::invalid_argument);
  EXPECT_THROW(checkComponentName("planner", "Random-Hop", {}), std::invalid_argument);
}

// A Config struct as a section: the same keys, defaults and comments in the same order, its
// isValid() the check, and back to the struct with the section's values.
struct HopConfig {
  double radius_m = 1.5;                     // Hop radius.
  int samples = 200;                         // Points per step.
  bool verbose = false;                      // Print steps.
  std::string mode = "first";                // first | best.
  std::vector<double> offset_m = {0, 0, 1};  // Offset.
  bool isValid(std::string* why) const {
    if (!(radius_m > 0)) return invalid(why, "radius_m", "must be > 0");
    if (mode != "first" && mode != "best") return invalid(why, "mode", "must be first or best");
    return true;
  }
  template <class V>
  void visit(V& v) {
    v("radius_m", radius_m, "hop radius [m]");
    v("samples", samples, "points per step");
    v("verbose", verbose, "print steps");
    v("mode", mode, "first | best");
    v("offset_m", offset_m, "offset x, y, z [m]");
  }
};

TEST(Params, ConfigStructsAsSectionsAndBack) {
  HopConfig d;
  d.samples = 7;
  Params p = paramsOf(d);
  Recorder from_struct, from_params;
  d.visit(from_struct);
  p.visit(from_params);
  EXPECT_EQ(from_params.lines, from_struct.lines);
  EXPECT_EQ(p.getInt("samples"), 7);
  std::string why;
  EXPECT_TRUE(p.isValid(&why)) << why;
  p.set("mode", std::string("worst"));
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_EQ(why, "mode: must be first or best");
  p.set("mode", std::string("best"));
  p.set("radius_m", 2.5);
  p.set("offset_m", std::vector<double>{1, 2, 3});
  const HopConfig back = configFrom<HopConfig>(p);
  EXPECT_EQ(back.radius_m, 2.5);
  EXPECT_EQ(back.samples, 7);
  EXPECT_EQ(back.mode, "best");
  EXPECT_EQ(back.offset_m, (std::vector<double>{1, 2, 3}));
  EXPECT_FALSE(back.verbose);
}

TEST(Config, SameConfigComparesEveryFieldAtFullPrecision) {
  HopConfig a, b;
  EXPECT_TRUE(sameConfig(a, b));
  b.radius_m = 1.5 + 1e-15;
  EXPECT_FALSE(sameConfig(a, b));
  b = a;
  b.offset_m[2] = 2;
  EXPECT_FALSE(sameConfig(a, b));
  b = a;
  b.mode = "best";
  EXPECT_FALSE(sameConfig(a, b));
}

}  // namespace
}  // namespace ooe
