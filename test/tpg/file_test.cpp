// The armada-tpg-1 file: written graphs read back the same, and broken files are refused with
// the field named.
#include <gtest/gtest.h>

#include "armada/collision/simd_checker.hpp"
#include "armada/common/json.hpp"
#include "armada/scene/scene_loader.hpp"
#include "armada/tpg/build.hpp"
#include "armada/tpg/tpg_file.hpp"
#include "support/temp_files.hpp"
#include "support/trajectory_checks.hpp"

namespace armada {
namespace {

using armada_test::replace_once;
using armada_test::throws_error_mentioning;

struct Built {
  Scene scene = load_scene("panda_two");
  Tpg graph;
  Built() {
    SimdChecker simd(scene);
    const Trajectory t = planned_trajectory(simd, "ready", "twist_left", 3);
    const TpgBuildOutcome b = build_tpg({&simd}, t, {});
    EXPECT_EQ(b.status, TpgBuildStatus::kSuccess) << b.message;
    graph = b.graph;
  }
};

TEST(TpgFile, RoundTripsExactly) {
  const Built b;
  Tpg g = b.graph;
  g.edges.push_back({0, 1, 1, 3});  // whatever the build found, the file must carry edges
  reduce_transitively(g);
  const std::string text = tpg_json(b.scene, "panda_two", g, {{"build_s", 0.25}});
  EXPECT_NE(text.find("\"format\": \"armada-tpg-1\""), std::string::npos);
  EXPECT_NE(text.find("\"joints\": [\"panda_joint1\""), std::string::npos);
  EXPECT_NE(text.find("\"build_s\": 0.25"), std::string::npos);
  const Tpg back = tpg_from_json(b.scene, text, "g.json");
  EXPECT_EQ(back.dt, g.dt);
  EXPECT_EQ(back.nodes, g.nodes);  // 17 significant digits: bit-exact doubles
  EXPECT_EQ(back.edges, g.edges);
  const Json doc = parse_json(text, "g.json");
  ASSERT_NE(doc.find("makespan"), nullptr);
  EXPECT_NEAR(doc.find("makespan")->number, tpg_makespan(g), 1e-12);
}

TEST(TpgFile, RefusesBrokenFilesNamingTheField) {
  const Built b;
  Tpg g = b.graph;
  g.edges = {{0, 1, 1, 2}};
  const std::string good = tpg_json(b.scene, "panda_two", g);
  const auto refused = [&](const std::string& text, const std::vector<std::string>& parts) {
    return throws_error_mentioning([&] { tpg_from_json(b.scene, text, "g.json"); }, parts);
  };
  EXPECT_TRUE(refused("", {"g.json", "line 1", "unexpected end"}));
  EXPECT_TRUE(refused("[1, 2]", {"not a JSON object"}));
  EXPECT_TRUE(refused(good.substr(0, good.size() / 2), {"g.json", "line"}));
  EXPECT_TRUE(refused(replace_once(good, "armada-tpg-1", "armada-tpg-9"), {"format", "armada-tpg-9"}));
  EXPECT_TRUE(refused(replace_once(good, "\"dt\": ", "\"dt\": \"x\", \"old\": "), {"dt", "wrong type"}));
  EXPECT_TRUE(refused(replace_once(good, "\"name\": \"panda1\"", "\"name\": \"panda7\""),
                      {"robots[1].name", "panda7"}));
  EXPECT_TRUE(refused(replace_once(good, "\"panda_joint7\"", "\"elbow\""),
                      {"robots[0].joints", "panda0"}));
  EXPECT_TRUE(refused(replace_once(good, "[0, 1, 1, 2]", "[0, 1, 1, 0]"), {"edges[0]", "start node"}));
  EXPECT_TRUE(refused(replace_once(good, "[0, 1, 1, 2]", "[0, 1, 1]"), {"edges[0]", "[i, a, j, b]"}));
  EXPECT_TRUE(refused(replace_once(good, "[0, 1, 1, 2]", "[0, 1.5, 1, 2]"), {"edges[0]", "whole"}));
  EXPECT_TRUE(refused(replace_once(good, "[0, 1, 1, 2]", "[0, 1, 1, 2], [1, 3, 0, 1]"),
                      {"edges", "cycle"}));
  EXPECT_TRUE(refused(replace_once(good, "[0, 1, 1, 2]", "[0, 99999, 1, 2]"),
                      {"edges[0]", "does not exist"}));
  // Nesting and size are bounded before anything is built.
  EXPECT_TRUE(refused(std::string(100, '[') + std::string(100, ']'), {"nested deeper"}));
  EXPECT_TRUE(refused(replace_once(good, "\"dt\": ", "\"dt\": 1e999, \"x\": "), {"dt", "positive"}));
  EXPECT_TRUE(refused(replace_once(good, "\"robots\"", "\"robots\\u00e9\""), {"ASCII"}));
}

TEST(Json, ParsesTheValueKinds) {
  const Json j = parse_json(R"({"a": [1, -2.5e1, true, false, null, "x\"\n"], "b": {}})", "t");
  ASSERT_EQ(j.type, Json::Type::kObject);
  const Json& a = *j.find("a");
  ASSERT_EQ(a.array.size(), 6u);
  EXPECT_EQ(a.array[1].number, -25);
  EXPECT_TRUE(a.array[2].boolean);
  EXPECT_FALSE(a.array[3].boolean);
  EXPECT_EQ(a.array[4].type, Json::Type::kNull);
  EXPECT_EQ(a.array[5].string, "x\"\n");
  EXPECT_EQ(j.find("b")->type, Json::Type::kObject);
  EXPECT_EQ(j.find("c"), nullptr);
  EXPECT_EQ(json_quote("a\"b\\\n"), "\"a\\\"b\\\\\\u000a\"");
  EXPECT_THROW(parse_json("{\"a\" 1}", "t"), Error);
  EXPECT_THROW(parse_json("[1,]", "t"), Error);
  EXPECT_THROW(parse_json("01x", "t"), Error);
}

}  // namespace
}  // namespace armada
