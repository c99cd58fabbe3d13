// Scene layer, loading: the shipped scenes and poses, name/path resolution, model lookup, and
// armada::Error messages (file + YAML field) for malformed scene and pose files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "armada/common/error.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

namespace fs = std::filesystem;
using armada_test::read_text;
using armada_test::replace_once;
using armada_test::TempDir;
using armada_test::throws_error_mentioning;

::testing::AssertionResult poses_near(const Pose& actual, const Pose& expected, double tol) {
  const double err = (actual.matrix() - expected.matrix()).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |difference| " << err << "\nactual:\n"
                                       << actual.matrix() << "\nexpected:\n"
                                       << expected.matrix();
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

// ---------------------------------------------------------------------------------------------
// Shipped scenes.

struct ShippedScene {
  const char* name;
  int robots, obstacles, attachments;
  std::vector<std::string> pose_names;  // file order
};

const std::vector<ShippedScene>& shipped() {
  static const std::vector<ShippedScene> scenes = {
      {"panda_two",
       2,
       7,
       0,
       {"ready", "twist_left", "twist_right", "mirror", "mirror_down", "left_push", "right_push",
        "coop_up", "coop_down", "tiled_up", "tiled_down"}},
      {"panda_two_rod",
       2,
       7,
       2,
       {"ready_pose", "left_up", "twist_left", "twist_right", "mirror", "mirror_down", "left_push",
        "right_push", "coop_up", "coop_down", "tiled_up", "tiled_down"}},
      {"panda_four",
       4,
       6,
       0,
       {"ready", "up", "down", "front", "back", "up_and_down", "front_and_back", "left_and_right",
        "center", "tiled_mess", "tiled_clean", "overlap", "pile_up"}},
      {"panda_four_bins",
       4,
       31,
       4,
       {"ready_pose", "up", "four_bins_1", "four_bins_2", "three_bins_1", "three_bins_2",
        "three_bins_3", "purple_yellow_1", "purple_yellow_2", "red_green", "blue", "red",
        "cross_throw", "mess"}},
  };
  return scenes;
}

void expect_shipped_counts(const Scene& s, const ShippedScene& e) {
  EXPECT_EQ(s.name(), e.name);
  ASSERT_EQ(s.robot_count(), e.robots);
  EXPECT_EQ(s.dof(), 7 * e.robots);
  EXPECT_EQ(static_cast<int>(s.obstacles().size()), e.obstacles);
  EXPECT_EQ(static_cast<int>(s.attachments().size()), e.attachments);
  EXPECT_EQ(s.versions().bases.size(), static_cast<size_t>(e.robots));
  for (int r = 0; r < e.robots; ++r) {
    const auto& robot = s.robots()[r];
    EXPECT_EQ(robot.name, "panda" + std::to_string(r));
    ASSERT_TRUE(robot.model);
    EXPECT_EQ(robot.model->dof(), 7);
    EXPECT_EQ(robot.model->sphere_count(), 59u);
    EXPECT_EQ(robot.offset, 7 * r);
    EXPECT_EQ(s.robot_index(robot.name), r);
  }
}

TEST(ShippedScenes, LoadByName) {
  for (const auto& e : shipped()) {
    SCOPED_TRACE(e.name);
    const Scene s = load_scene(e.name);
    expect_shipped_counts(s, e);
  }
}

TEST(ShippedScenes, LoadByRelativeAndAbsolutePath) {
  for (const auto& e : shipped()) {
    SCOPED_TRACE(e.name);
    const std::string rel = std::string("config/envs/") + e.name + ".yaml";
    expect_shipped_counts(load_scene(rel), e);
    expect_shipped_counts(load_scene(fs::absolute(rel).string()), e);
  }
}

TEST(ShippedScenes, FieldsMatchTheYaml) {
  const Scene s = load_scene("panda_two_rod");
  EXPECT_TRUE(
      poses_near(s.robots()[0].base, pose_from_xyz_rpy({0.4, 0, 0.1}, {0, 0, 3.141592654}), 1e-12));
  EXPECT_TRUE(poses_near(s.robots()[1].base, pose_from_xyz_rpy({-0.4, 0, 0.1}, {0, 0, 0}), 1e-12));
  // Both robots share one model, read from the shipped config folder.
  EXPECT_EQ(s.robots()[0].model, s.robots()[1].model);
  EXPECT_TRUE(same_file(s.robots()[0].model->source, config_dir() + "/robots/panda_vamp/panda_vamp.urdf"));

  const int t3 = s.obstacle_index("table_segment_3");
  ASSERT_GE(t3, 0);
  const Obstacle& o = s.obstacles()[t3];
  EXPECT_EQ(o.shape.type, ShapeType::kBox);
  EXPECT_DOUBLE_EQ(o.shape.size.x(), 0.2);
  EXPECT_DOUBLE_EQ(o.shape.size.y(), 0.9);
  EXPECT_DOUBLE_EQ(o.shape.size.z(), 0.1);
  EXPECT_TRUE(poses_near(o.pose, pose_from_xyz_rpy({0.4, 0.55, 0.05}, {0, 0, 0}), 1e-12));
  EXPECT_EQ(s.obstacles()[0].name, "table_segment_0");  // file order
  EXPECT_EQ(s.obstacles()[6].name, "table_segment_6");

  const int rod = s.attachment_index("panda1_rod");
  ASSERT_EQ(rod, 1);
  const Attachment& a = s.attachments()[rod];
  EXPECT_EQ(a.robot, 1);
  EXPECT_EQ(a.link, "panda_link8");
  EXPECT_EQ(a.shape.type, ShapeType::kCylinder);
  EXPECT_DOUBLE_EQ(a.shape.radius, 0.015);
  EXPECT_DOUBLE_EQ(a.shape.length, 0.5);
  EXPECT_TRUE(poses_near(a.pose, pose_from_xyz_rpy({0, 0, 0.1}, {0, 1.570796327, 0}), 1e-12));
  EXPECT_EQ(a.allowed_contacts,
            (std::vector<std::string>{"panda_hand", "panda_leftfinger", "panda_rightfinger"}));
  EXPECT_EQ(s.attachments()[0].robot, 0);
}

TEST(ShippedScenes, PosesKeepFileOrderAndFitTheScene) {
  for (const auto& e : shipped()) {
    SCOPED_TRACE(e.name);
    const Scene s = load_scene(e.name);
    const auto poses = load_poses(e.name, s);
    std::vector<std::string> names;
    for (const auto& p : poses) {
      names.push_back(p.name);
      ASSERT_EQ(static_cast<int>(p.config.size()), s.dof()) << p.name;
      // Every shipped pose is a valid configuration (finite, within the URDF limits).
      EXPECT_NO_THROW(s.check_config(p.config.data(), static_cast<int>(p.config.size()), p.name))
          << p.name;
    }
    EXPECT_EQ(names, e.pose_names);
    // Same result by path.
    const auto by_path = load_poses(std::string("config/poses/") + e.name + ".yaml", s);
    ASSERT_EQ(by_path.size(), poses.size());
    for (size_t i = 0; i < poses.size(); ++i) {
      EXPECT_EQ(by_path[i].name, poses[i].name);
      EXPECT_EQ(by_path[i].config, poses[i].config);
    }
  }
}

TEST(ShippedScenes, PoseVectorsLandAtRobotOffsets) {
  const Scene s = load_scene("panda_two");
  const auto poses = load_poses("panda_two", s);
  ASSERT_GE(poses.size(), 2u);
  ASSERT_EQ(poses[1].name, "twist_left");
  const std::vector<double> expected = {0.2949,  0.3483, 0.7807, -1.6474, 0.0,    2.082, 0.0,
                                        -1.4202, 1.0485, 0.284,  -1.5,    2.2535, 1.0,   0.0};
  EXPECT_EQ(poses[1].config, expected);

  const Scene four = load_scene("panda_four");
  const auto fp = load_poses("panda_four", four);
  ASSERT_EQ(fp.back().name, "pile_up");
  const std::vector<double> last_robot = {0.0, -0.2675, -0.0689, -2.3144, 1.4884, 2.3879, 1.3507};
  EXPECT_EQ(std::vector<double>(fp.back().config.begin() + 21, fp.back().config.end()), last_robot);
}

// ---------------------------------------------------------------------------------------------
// Name / path resolution and model lookup.

// Sets an environment variable for the lifetime of the guard.
class EnvGuard {
 public:
  EnvGuard(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) {
      old_ = old;
      had_ = true;
    }
    setenv(name, value.c_str(), 1);
  }
  ~EnvGuard() {
    if (had_)
      setenv(name_, old_.c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

TEST(SceneResolution, NamesGoToTheConfigFolderPathsStayAsGiven) {
  EXPECT_TRUE(same_file(resolve_scene_path("panda_two"), "config/envs/panda_two.yaml"));
  EXPECT_EQ(fs::path(resolve_scene_path("panda_two")),
            fs::path(config_dir()) / "envs" / "panda_two.yaml");
  EXPECT_EQ(resolve_scene_path("config/envs/panda_two.yaml"), "config/envs/panda_two.yaml");
  EXPECT_EQ(resolve_scene_path("/some/where/else.yaml"), "/some/where/else.yaml");
  EXPECT_EQ(resolve_scene_path("local.yaml"), "local.yaml");
}

TEST(SceneResolution, ConfigDirOverrideFromEnvironment) {
  TempDir dir;
  dir.write("robots/panda/panda.urdf", read_text("config/robots/panda_vamp/panda_vamp.urdf"));
  dir.write("robots/panda/panda.srdf", read_text("config/robots/panda_vamp/panda_vamp.srdf"));
  dir.write("envs/alt.yaml", "robots:\n- name: solo\n  model: panda\n");
  EnvGuard env("ARMADA_CONFIG_DIR", dir.path());
  EXPECT_EQ(config_dir(), dir.path());
  const Scene s = load_scene("alt");
  EXPECT_EQ(s.name(), "alt");  // no name key: the file stem
  ASSERT_EQ(s.robot_count(), 1);
  EXPECT_TRUE(same_file(s.robots()[0].model->source, dir.path() + "/robots/panda/panda.urdf"));
}

TEST(SceneResolution, ModelBesideTheSceneWins) {
  TempDir dir;
  // A local "panda" with a narrower joint 1, and a second model under another name.
  const std::string narrowed =
      replace_once(read_text("config/robots/panda_vamp/panda_vamp.urdf"),
                   "lower=\"-2.9671\" upper=\"2.9671\"", "lower=\"-1.0\" upper=\"1.0\"");
  const std::string srdf = read_text("config/robots/panda_vamp/panda_vamp.srdf");
  dir.write("robots/panda/panda.urdf", narrowed);
  dir.write("robots/panda/panda.srdf", srdf);
  dir.write("robots/mybot/mybot.urdf", read_text("config/robots/panda_vamp/panda_vamp.urdf"));
  dir.write("robots/mybot/mybot.srdf", srdf);
  const std::string scene =
      dir.write("envs/local.yaml",
                "name: local\nrobots:\n- name: a\n  model: panda\n- name: b\n  model: mybot\n");
  const Scene s = load_scene(scene);
  ASSERT_EQ(s.robot_count(), 2);
  EXPECT_TRUE(same_file(s.robots()[0].model->source, dir.path() + "/robots/panda/panda.urdf"));
  EXPECT_DOUBLE_EQ(s.robots()[0].model->joints[0].upper, 1.0);
  EXPECT_TRUE(same_file(s.robots()[1].model->source, dir.path() + "/robots/mybot/mybot.urdf"));
  EXPECT_EQ(s.dof(), 14);
}

// ---------------------------------------------------------------------------------------------
// A temporary scene exercising every field, and malformed variants of it.

const std::string kScene = R"(name: tmp_scene
robots:
- name: left
  model: panda
  base:
    xyz: [0.4, 0.0, 0.1]
    rpy: [0.0, 0.0, 3.14]
- name: right
  model: panda
obstacles:
- name: wall
  shape: box
  size: [0.1, 2.0, 1.0]
  pose:
    xyz: [0.0, 0.0, 0.5]
- name: ball
  shape: sphere
  radius: 0.1
  pose:
    xyz: [0.0, 0.5, 0.5]
    rpy: [0.0, 0.0, 0.3]
- name: post
  shape: capsule
  radius: 0.05
  length: 0.4
attachments:
- name: rod
  robot: right
  link: panda_link8
  shape: cylinder
  radius: 0.01
  length: 0.3
  pose:
    xyz: [0.0, 0.0, 0.1]
  allowed_contacts: [panda_hand, panda_leftfinger]
)";

class TempScene : public ::testing::Test {
 protected:
  TempDir dir;
  std::string write(const std::string& text) { return dir.write("envs/tmp_scene.yaml", text); }
  // Loads `text` and expects an armada::Error naming the file and every string in `mentions`.
  ::testing::AssertionResult fails(const std::string& text, std::vector<std::string> mentions) {
    const std::string path = write(text);
    mentions.insert(mentions.begin(), path);
    return throws_error_mentioning([&] { load_scene(path); }, mentions);
  }
  ::testing::AssertionResult edit_fails(const std::string& from, const std::string& to,
                                        const std::vector<std::string>& mentions) {
    return fails(replace_once(kScene, from, to), mentions);
  }
  static std::string without_attachments() { return kScene.substr(0, kScene.find("attachments:")); }
};

TEST_F(TempScene, EveryFieldIsRead) {
  const Scene s = load_scene(write(kScene));
  EXPECT_EQ(s.name(), "tmp_scene");
  ASSERT_EQ(s.robot_count(), 2);
  EXPECT_EQ(s.dof(), 14);
  EXPECT_EQ(s.robots()[0].name, "left");
  EXPECT_EQ(s.robots()[1].offset, 7);
  EXPECT_TRUE(
      poses_near(s.robots()[0].base, pose_from_xyz_rpy({0.4, 0, 0.1}, {0, 0, 3.14}), 1e-12));
  EXPECT_TRUE(poses_near(s.robots()[1].base, Pose::Identity(), 0));  // base omitted

  ASSERT_EQ(s.obstacles().size(), 3u);
  const Obstacle& wall = s.obstacles()[0];
  EXPECT_EQ(wall.name, "wall");
  EXPECT_EQ(wall.shape.type, ShapeType::kBox);
  EXPECT_EQ(wall.shape.size, Eigen::Vector3d(0.1, 2.0, 1.0));
  EXPECT_TRUE(poses_near(wall.pose, pose_from_xyz_rpy({0, 0, 0.5}, {0, 0, 0}), 1e-12));  // no rpy
  const Obstacle& ball = s.obstacles()[1];
  EXPECT_EQ(ball.shape.type, ShapeType::kSphere);
  EXPECT_DOUBLE_EQ(ball.shape.radius, 0.1);
  EXPECT_TRUE(poses_near(ball.pose, pose_from_xyz_rpy({0, 0.5, 0.5}, {0, 0, 0.3}), 1e-12));
  const Obstacle& post = s.obstacles()[2];
  EXPECT_EQ(post.shape.type, ShapeType::kCapsule);
  EXPECT_DOUBLE_EQ(post.shape.radius, 0.05);
  EXPECT_DOUBLE_EQ(post.shape.length, 0.4);
  EXPECT_TRUE(poses_near(post.pose, Pose::Identity(), 0));  // pose omitted

  ASSERT_EQ(s.attachments().size(), 1u);
  const Attachment& rod = s.attachments()[0];
  EXPECT_EQ(rod.name, "rod");
  EXPECT_EQ(rod.robot, 1);
  EXPECT_EQ(rod.link, "panda_link8");
  EXPECT_EQ(rod.shape.type, ShapeType::kCylinder);
  EXPECT_DOUBLE_EQ(rod.shape.radius, 0.01);
  EXPECT_DOUBLE_EQ(rod.shape.length, 0.3);
  EXPECT_EQ(rod.allowed_contacts, (std::vector<std::string>{"panda_hand", "panda_leftfinger"}));
}

TEST_F(TempScene, NameDefaultsToFileStemAndListsMayBeEmpty) {
  const std::string path = dir.write(
      "envs/stem_only.yaml", "robots:\n- name: a\n  model: panda\nobstacles:\nattachments: []\n");
  const Scene s = load_scene(path);
  EXPECT_EQ(s.name(), "stem_only");
  EXPECT_TRUE(s.obstacles().empty());
  EXPECT_TRUE(s.attachments().empty());
}

TEST_F(TempScene, MissingFile) {
  const std::string path = dir.path() + "/envs/none.yaml";
  EXPECT_TRUE(throws_error_mentioning([&] { load_scene(path); }, {path}));
  EXPECT_TRUE(
      throws_error_mentioning([] { load_scene("no_such_scene"); }, {"envs/no_such_scene.yaml"}));
}

TEST_F(TempScene, BadYamlSyntax) {
  EXPECT_TRUE(edit_fails("size: [0.1, 2.0, 1.0]", "size: [0.1, 2.0, 1.0", {"YAML"}));
  EXPECT_TRUE(fails("robots: [a\nobstacles: {b: c\n", {"YAML"}));
  EXPECT_TRUE(edit_fails("  shape: box\n", "  shape: box\n\t size: 1\n", {"YAML"}));
}

TEST_F(TempScene, WrongDocumentStructure) {
  EXPECT_TRUE(fails("- just\n- a list\n", {"mapping"}));
  EXPECT_TRUE(fails("name: x\n", {"robots", "missing"}));
  EXPECT_TRUE(fails("robots: []\n", {"robots"}));
  EXPECT_TRUE(fails("robots: panda\n", {"robots"}));
  EXPECT_TRUE(fails("robots:\n- name: a\n  model: panda\nobstacles: {a: 1}\n", {"obstacles"}));
  EXPECT_TRUE(
      edit_fails("- name: right\n  model: panda\n", "- name: right\n", {"robots[1].model"}));
  EXPECT_TRUE(edit_fails("- name: wall\n", "- nme: wall\n", {"obstacles[0].name"}));
  EXPECT_TRUE(edit_fails("  size: [0.1, 2.0, 1.0]\n", "", {"obstacles[0].size", "missing"}));
  EXPECT_TRUE(edit_fails("  length: 0.4\n", "", {"obstacles[2].length"}));
  EXPECT_TRUE(edit_fails("  link: panda_link8\n", "", {"attachments[0].link"}));
}

TEST_F(TempScene, UnknownModel) {
  EXPECT_TRUE(edit_fails(
      "  model: panda\n  base:", "  model: nosuchbot\n  base:", {"robots[0].model", "nosuchbot"}));
}

TEST_F(TempScene, UnknownObstacleShape) {
  EXPECT_TRUE(edit_fails("shape: sphere", "shape: cone", {"obstacles[1].shape", "cone"}));
  EXPECT_TRUE(edit_fails("shape: cylinder", "shape: torus", {"attachments[0].shape", "torus"}));
}

TEST_F(TempScene, WrongVectorLength) {
  EXPECT_TRUE(
      edit_fails("xyz: [0.0, 0.0, 0.5]", "xyz: [0.0, 0.5]", {"obstacles[0].pose.xyz", "3"}));
  EXPECT_TRUE(edit_fails("xyz: [0.4, 0.0, 0.1]", "xyz: [0.4, 0.0]", {"robots[0].base.xyz"}));
  EXPECT_TRUE(
      edit_fails("rpy: [0.0, 0.0, 0.3]", "rpy: [0.0, 0.0, 0.3, 0.1]", {"obstacles[1].pose.rpy"}));
  EXPECT_TRUE(edit_fails("size: [0.1, 2.0, 1.0]", "size: [0.1, 2.0]", {"obstacles[0].size"}));
  EXPECT_TRUE(edit_fails("xyz: [0.0, 0.0, 0.1]", "xyz: 0.1", {"attachments[0].pose.xyz"}));
}

TEST_F(TempScene, NonFiniteNumbers) {
  EXPECT_TRUE(edit_fails("size: [0.1, 2.0, 1.0]", "size: [0.1, .nan, 1.0]",
                         {"obstacles[0].size[1]", "finite"}));
  EXPECT_TRUE(edit_fails("rpy: [0.0, 0.0, 3.14]", "rpy: [0.0, 0.0, .inf]",
                         {"robots[0].base.rpy[2]", "finite"}));
  EXPECT_TRUE(edit_fails("radius: 0.1\n", "radius: -.inf\n", {"obstacles[1].radius", "finite"}));
  EXPECT_TRUE(edit_fails("xyz: [0.0, 0.0, 0.1]", "xyz: [0.0, .NaN, 0.1]",
                         {"attachments[0].pose.xyz[1]", "finite"}));
  EXPECT_TRUE(edit_fails("length: 0.3", "length: .Inf", {"attachments[0].length", "finite"}));
}

TEST_F(TempScene, NonNumbers) {
  EXPECT_TRUE(edit_fails("radius: 0.1\n", "radius: big\n", {"obstacles[1].radius", "big"}));
  EXPECT_TRUE(
      edit_fails("size: [0.1, 2.0, 1.0]", "size: [0.1, [2.0], 1.0]", {"obstacles[0].size[1]"}));
}

TEST_F(TempScene, UnknownAttachmentLink) {
  EXPECT_TRUE(edit_fails("link: panda_link8", "link: panda_link42",
                         {"attachments[0].link", "panda_link42"}));
  EXPECT_TRUE(edit_fails("panda_leftfinger]", "panda_thumb]",
                         {"attachments[0].allowed_contacts[1]", "panda_thumb"}));
}

TEST_F(TempScene, UnknownAttachmentRobot) {
  EXPECT_TRUE(edit_fails("robot: right", "robot: ghost", {"attachments[0].robot", "ghost"}));
}

TEST_F(TempScene, NonPositiveSizes) {
  EXPECT_TRUE(edit_fails("radius: 0.1\n", "radius: -0.1\n", {"obstacle 'ball'", "radius"}));
  EXPECT_TRUE(edit_fails("length: 0.4", "length: 0", {"obstacle 'post'", "length"}));
  EXPECT_TRUE(
      edit_fails("size: [0.1, 2.0, 1.0]", "size: [0.1, 0.0, 1.0]", {"obstacle 'wall'", "size"}));
  EXPECT_TRUE(edit_fails("radius: 0.01", "radius: -0.01", {"attachment 'rod'", "radius"}));
}

TEST_F(TempScene, DuplicateNames) {
  EXPECT_TRUE(edit_fails("- name: ball", "- name: wall", {"obstacle 'wall'"}));
  EXPECT_TRUE(fails(kScene + "- name: rod\n  robot: left\n  link: panda_hand\n  shape: sphere\n"
                             "  radius: 0.02\n",
                    {"attachment 'rod'"}));
  EXPECT_TRUE(fails(replace_once(without_attachments(), "- name: right", "- name: left"),
                    {"duplicate robot name", "left"}));
}

// ---------------------------------------------------------------------------------------------
// Pose files against the shipped two-robot scene (robots panda0, panda1).

const std::string kPoses = R"(robot_order: [panda0, panda1]
poses:
  zebra:
  - [0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0]
  - [0.1, 0.2, 0.3, -1.4, 0.5, 1.6, 0.7]
  apple:
  - [0.5, -0.5, 0.0, -2.0, 0.0, 2.0, 0.0]
  - [-0.5, 0.5, 0.0, -2.0, 0.0, 2.0, 0.0]
)";

class TempPoses : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new Scene(load_scene("panda_two")); }
  static void TearDownTestSuite() {
    delete scene_;
    scene_ = nullptr;
  }
  TempDir dir;
  std::vector<NamedPose> load(const std::string& text) {
    return load_poses(dir.write("poses.yaml", text), *scene_);
  }
  ::testing::AssertionResult fails(const std::string& text, std::vector<std::string> mentions) {
    const std::string path = dir.write("poses.yaml", text);
    mentions.insert(mentions.begin(), path);
    return throws_error_mentioning([&] { load_poses(path, *scene_); }, mentions);
  }
  ::testing::AssertionResult edit_fails(const std::string& from, const std::string& to,
                                        const std::vector<std::string>& mentions) {
    return fails(replace_once(kPoses, from, to), mentions);
  }
  static Scene* scene_;
};
Scene* TempPoses::scene_ = nullptr;

TEST_F(TempPoses, FileOrderAndOffsets) {
  const auto poses = load(kPoses);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].name, "zebra");
  EXPECT_EQ(poses[1].name, "apple");
  EXPECT_EQ(poses[0].config, (std::vector<double>{0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 0.1, 0.2, 0.3,
                                                  -1.4, 0.5, 1.6, 0.7}));
}

TEST_F(TempPoses, RobotOrderPermutesVectors) {
  const auto swapped = load(replace_once(kPoses, "[panda0, panda1]", "[panda1, panda0]"));
  ASSERT_EQ(swapped.size(), 2u);
  EXPECT_EQ(swapped[0].config, (std::vector<double>{0.1, 0.2, 0.3, -1.4, 0.5, 1.6, 0.7, 0.0, 0.0,
                                                    0.0, -1.0, 0.0, 1.0, 0.0}));
  const auto implicit = load(replace_once(kPoses, "robot_order: [panda0, panda1]\n", ""));
  ASSERT_EQ(implicit.size(), 2u);
  EXPECT_EQ(implicit[0].config, load(kPoses)[0].config);
}

TEST_F(TempPoses, WrongNumberOfRobots) {
  EXPECT_TRUE(edit_fails("  - [0.1, 0.2, 0.3, -1.4, 0.5, 1.6, 0.7]\n", "", {"poses.zebra"}));
  EXPECT_TRUE(edit_fails("  - [-0.5, 0.5, 0.0, -2.0, 0.0, 2.0, 0.0]\n",
                         "  - [-0.5, 0.5, 0.0, -2.0, 0.0, 2.0, 0.0]\n  - [0, 0, 0, 0, 0, 0, 0]\n",
                         {"poses.apple"}));
}

TEST_F(TempPoses, WrongVectorLength) {
  EXPECT_TRUE(edit_fails("[0.1, 0.2, 0.3, -1.4, 0.5, 1.6, 0.7]", "[0.1, 0.2, 0.3, -1.4, 0.5, 1.6]",
                         {"poses.zebra[1]", "7"}));
  EXPECT_TRUE(edit_fails("[0.5, -0.5, 0.0, -2.0, 0.0, 2.0, 0.0]",
                         "[0.5, -0.5, 0.0, -2.0, 0.0, 2.0, 0.0, 0.0]", {"poses.apple[0]"}));
}

TEST_F(TempPoses, NonFiniteValue) {
  EXPECT_TRUE(edit_fails("[0.0, 0.0, 0.0, -1.0,", "[0.0, 0.0, 0.0, .nan,",
                         {"poses.zebra[0][3]", "finite"}));
}

TEST_F(TempPoses, UnknownRobotInRobotOrder) {
  EXPECT_TRUE(edit_fails("[panda0, panda1]", "[panda0, ghost]", {"robot_order[1]", "ghost"}));
}

TEST_F(TempPoses, RobotOrderOfWrongLength) {
  EXPECT_TRUE(edit_fails("[panda0, panda1]", "[panda0]", {"robot_order", "2"}));
  EXPECT_TRUE(edit_fails("[panda0, panda1]", "[panda0, panda1, panda0]", {"robot_order"}));
}

// Naming a robot twice leaves the other robot's joints silently at zero.
TEST_F(TempPoses, RobotOrderNamingARobotTwice) {
  EXPECT_TRUE(edit_fails("[panda0, panda1]", "[panda0, panda0]", {"robot_order"}));
}

TEST_F(TempPoses, WrongDocumentStructure) {
  EXPECT_TRUE(fails("robot_order: [panda0, panda1]\n", {"poses", "missing"}));
  EXPECT_TRUE(fails("poses: [1, 2]\n", {"poses"}));
  EXPECT_TRUE(fails("poses: {a: [1, 2}\n", {"YAML"}));
  const std::string path = dir.path() + "/missing.yaml";
  EXPECT_TRUE(throws_error_mentioning([&] { load_poses(path, *scene_); }, {path}));
  EXPECT_TRUE(throws_error_mentioning([&] { load_poses("no_such_poses", *scene_); },
                                      {"poses/no_such_poses.yaml"}));
}

}  // namespace
}  // namespace armada
