// Padding (Scene::padding): robot geometry grows by the padding against obstacles and other
// robots, not against the robot's own links; both backends agree with the double-precision
// reference on random states, certified motions keep the padding between their states, and a
// change of padding reaches checkers that already exist.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "armada/baseline/fcl_checker.hpp"
#include "armada/collision/simd_checker.hpp"
#include "armada/collision/sweep.hpp"
#include "armada/scene/scene_loader.hpp"
#include "support/reference_checker.hpp"
#include "support/scene_helpers.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

// The Panda's ready pose (panda_four's pose file).
const std::vector<double> kReady = {0.0, -0.5, 0.0, -1.5, 0.0, 1.0, 0.0};

Scene padded(Scene scene, double padding) {
  scene.set_padding(padding);
  return scene;
}

// What padding means, from the unpadded reference's distances: a pair collides when its
// distance is at most the padding it carries (none within a robot, one per robot body
// otherwise).
double padded_clearance(test::ReferenceChecker& unpadded, const double* q, double padding) {
  double c = INFINITY;
  for (const auto& n : unpadded.near_contacts(q, 1.0)) {
    const double carried = n.contact.kind == ContactKind::kSelf          ? 0.0
                           : n.contact.kind == ContactKind::kEnvironment ? padding
                                                                         : 2 * padding;
    c = std::min(c, n.distance - carried);
  }
  return c;
}

TEST(Padding, TheSceneRefusesWhatIsNotAPadding) {
  Scene scene = load_scene("panda_two");
  for (const double bad : {-1e-3, double(NAN), double(INFINITY), Scene::kMaxPadding * 1.01})
    EXPECT_TRUE(armada_test::throws_error_mentioning([&] { scene.set_padding(bad); },
                                                     {"padding", "[0, 0.5]"}));
  EXPECT_EQ(scene.padding(), 0);
  const auto before = scene.versions().filters;
  scene.set_padding(0.02);
  EXPECT_EQ(scene.padding(), 0.02);
  EXPECT_NE(scene.versions().filters, before) << "checkers would not see the change";
}

TEST(Padding, SceneFilesCarryIt) {
  const armada_test::TempDir dir;
  const std::string text = armada_test::read_text(resolve_scene_path("panda_single"));
  const std::string good = dir.write("envs/good.yaml", "padding: 0.015\n" + text);
  EXPECT_EQ(load_scene(good).padding(), 0.015);
  EXPECT_EQ(load_scene("panda_single").padding(), 0);
  const std::string bad = dir.write("envs/bad.yaml", "padding: -0.01\n" + text);
  EXPECT_TRUE(armada_test::throws_error_mentioning([&] { load_scene(bad); },
                                                   {"bad.yaml", "padding"}));
}

// The reference's padded verdict is the definition above (it is the yardstick below).
TEST(Padding, TheReferenceMeasuresWhatPaddingMeans) {
  for (const std::string name : {"panda_four", "panda_two_rod"}) {
    const Scene scene = load_scene(name);
    test::ReferenceChecker unpadded(scene), ref(padded(scene, 0.03));
    std::mt19937_64 rng(3);
    for (int i = 0; i < 200; ++i) {
      const auto q = random_config(scene, rng);
      // Below 0.5 m the pairs within 1 m decide it; penetration depths beyond 1 cm do not
      // matter to a verdict.
      const auto clamp = [](double c) { return std::clamp(c, -0.01, 0.5); };
      const double want = clamp(padded_clearance(unpadded, q.data(), 0.03));
      EXPECT_NEAR(clamp(ref.signed_clearance(q.data())), want, 1e-9) << name;
    }
  }
}

class PaddedBackend : public ::testing::TestWithParam<std::string> {};

// Random states: a backend's padded verdict is the reference's, but for states within rounding
// of the boundary. Attached shapes grow as boxes and cylinders with square edges (a little more
// than their rounded neighbourhood), so with the rods a backend may refuse a few states the
// reference accepts, never the other way round. Among the states are some whose own links come
// closer than twice the padding while the state is valid: a backend that padded self tests
// would refuse them.
TEST_P(PaddedBackend, AgreesWithTheReferenceOnRandomStates) {
  const double padding = 0.02;
  for (const std::string name : {"panda_four", "panda_two_rod"}) {
    const Scene scene = load_scene(name);
    test::ReferenceChecker unpadded(scene), ref(padded(scene, padding));
    auto checker = make_backend(GetParam(), padded(scene, padding));
    auto plain = make_backend(GetParam(), scene);
    std::mt19937_64 rng(11);
    int valid = 0, valid_unpadded = 0, refused_more = 0, self_close = 0, states = 0;
    while (states < 3000) {
      const auto q = random_config(scene, rng);
      const double c = ref.signed_clearance(q.data());
      if (std::abs(c) < 1e-4) continue;
      ++states;
      const bool want = c > 0, got = checker->valid(q);
      valid += got;
      valid_unpadded += plain->valid(q);
      if (got) {
        EXPECT_TRUE(want) << name << ": accepted a state closer than the padding";
      }
      if (want && !got) ++refused_more;
      if (want)
        for (const auto& n : unpadded.near_contacts(q.data(), 2 * padding))
          self_close += n.contact.kind == ContactKind::kSelf;
    }
    EXPECT_LT(valid, valid_unpadded) << name << ": the padding changed nothing";
    EXPECT_GT(self_close, 0) << name << ": no state tests the unpadded self check";
    if (name == "panda_four")
      EXPECT_EQ(refused_more, 0) << name;
    else
      EXPECT_LE(refused_more, states / 200) << name;
  }
}

// A robot's own links are not padded: one Panda alone, at its ready pose, stays valid at the
// largest padding although its links come far closer to each other than twice that.
TEST_P(PaddedBackend, OwnLinksAreCheckedUnpadded) {
  const Scene shipped = load_scene("panda_single");
  const Scene alone("alone", {shipped.robots()[0]}, {}, {});
  const std::vector<double> ready = kReady;
  test::ReferenceChecker unpadded(alone);
  EXPECT_FALSE(unpadded.near_contacts(ready.data(), 2 * Scene::kMaxPadding).empty());
  EXPECT_TRUE(make_backend(GetParam(), padded(alone, Scene::kMaxPadding))->valid(ready));
}

// Parts fixed to the base are checked once per scene version: they carry the padding too.
TEST_P(PaddedBackend, TheBaseCarriesThePadding) {
  const Scene shipped = load_scene("panda_single");
  const Scene scene("floor", {shipped.robots()[0]},
                    {shipped.obstacles()[shipped.obstacle_index("floor")]}, {});
  const std::vector<double> ready = kReady;
  test::ReferenceChecker unpadded(scene);
  double base_gap = INFINITY;  // link0 to the floor
  for (const auto& n : unpadded.near_contacts(ready.data(), 0.2))
    if (n.contact.first == "panda0/panda_link0" && n.contact.second == "floor")
      base_gap = n.distance;
  ASSERT_LT(base_gap, 0.15);
  double other = INFINITY;  // everything else
  for (const auto& n : unpadded.near_contacts(ready.data(), 1.0))
    if (n.contact.first != "panda0/panda_link0" || n.contact.second != "floor")
      other = std::min(other, n.contact.kind == ContactKind::kSelf ? INFINITY : n.distance);
  ASSERT_GT(other, base_gap + 0.01) << "the floor is not the nearest obstacle";
  auto checker = make_backend(GetParam(), padded(scene, base_gap - 0.002));
  EXPECT_TRUE(checker->valid(ready));
  checker->scene().set_padding(base_gap + 0.002);
  const auto contacts = checker->contacts(ready.data(), true);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].first, "panda0/panda_link0");
  EXPECT_EQ(contacts[0].second, "floor");
}

// A change of padding reaches a checker that already compiled the scene, and back.
TEST_P(PaddedBackend, AChangeOfPaddingReachesTheChecker) {
  const Scene scene = load_scene("panda_two");
  const std::vector<double> reach = named_pose(scene, "panda_two", "ready");
  test::ReferenceChecker unpadded(scene);
  double gap = INFINITY;  // to obstacles and the other arm
  for (const auto& n : unpadded.near_contacts(reach.data(), 1.0))
    if (n.contact.kind != ContactKind::kSelf) gap = std::min(gap, n.distance);
  ASSERT_GT(gap, 0.01);
  ASSERT_LT(gap, 0.4);
  auto checker = make_backend(GetParam(), scene);
  EXPECT_TRUE(checker->valid(reach));
  checker->scene().set_padding(gap + 1e-3);  // the nearest pair now overlaps
  EXPECT_FALSE(checker->valid(reach));
  checker->scene().set_padding(0);
  EXPECT_TRUE(checker->valid(reach));
}

// Certified motions with padding: what a backend certifies keeps the padding at 64 states along
// it by the padded reference (the sweep bound covers the grown bodies).
TEST_P(PaddedBackend, CertifiedMotionsKeepThePaddingAllAlong) {
  const Scene scene = padded(load_scene("panda_four"), 0.02);
  test::ReferenceChecker ref(scene);
  auto checker = make_backend(GetParam(), scene);
  std::mt19937_64 rng(7);
  int certified = 0, motions = 0;
  double worst = INFINITY;
  while (motions < 60) {
    const auto a = random_config(scene, rng);
    std::vector<double> b;
    for (const auto& r : scene.robots())
      for (int j = 0; j < r.model->dof(); ++j) {
        const auto& jl = r.model->joints[j];
        const double step = std::uniform_real_distribution<double>(-0.4, 0.4)(rng);
        b.push_back(std::clamp(a[r.offset + j] + step, jl.lower, jl.upper));
      }
    if (!checker->valid(a)) continue;
    ++motions;
    if (!checker->motion_valid(a, b)) continue;
    ++certified;
    for (int k = 0; k <= 64; ++k) {
      std::vector<double> q(a.size());
      for (size_t j = 0; j < q.size(); ++j) q[j] = a[j] + k / 64.0 * (b[j] - a[j]);
      worst = std::min(worst, ref.signed_clearance(q.data()));
    }
  }
  EXPECT_GT(certified, 5);
  EXPECT_GE(worst, -1e-6) << "a certified motion comes closer than the padding";
}

INSTANTIATE_TEST_SUITE_P(Backends, PaddedBackend, ::testing::Values("simd", "fcl", "reference"),
                         [](const auto& info) { return info.param; });

// Padded bodies reach the padding further from every axis that moves them.
TEST(Padding, SweepRatesGrowByThePadding) {
  const Scene scene = load_scene("panda_single");
  const SweepRates plain = sweep_rates(scene), grown = sweep_rates(padded(scene, 0.05));
  ASSERT_EQ(plain.link.size(), grown.link.size());
  for (size_t i = 0; i < plain.link[0].size(); ++i) {
    if (plain.link[0][i] == 0) {
      EXPECT_EQ(grown.link[0][i], 0);
    } else {
      EXPECT_NEAR(grown.link[0][i], plain.link[0][i] + 0.05, 1e-12);
    }
  }
}

}  // namespace
}  // namespace armada
