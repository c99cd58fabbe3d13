// The attachments' sphere covers: cover_size counts exactly the spheres cover_shape builds, and
// a shape whose cover would be too large is refused from its dimensions, before anything is
// allocated (a 70 x 70 x 0.01 m plate would need 49 million spheres).
#include <gtest/gtest.h>

#include <random>

#include "armada/collision/simd_checker.hpp"
#include "support/temp_files.hpp"

namespace armada {
namespace {

Shape shape(ShapeType type, double a, double b, double c) {
  Shape s;
  s.type = type;
  s.size = {a, b, c};
  s.radius = a;
  s.length = b;
  return s;
}

TEST(SphereCover, SizeCountsWhatTheCoverBuilds) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.005, 0.5);
  for (int trial = 0; trial < 400; ++trial) {
    const auto type = static_cast<ShapeType>(trial % 4);
    const Shape s = shape(type, u(rng), u(rng), u(rng));
    SCOPED_TRACE(std::string(shape_name(type)) + " " + std::to_string(trial));
    const double n = SimdChecker::cover_size(s);
    if (n > SimdChecker::kMaxCoverSpheres) continue;
    EXPECT_EQ(static_cast<double>(SimdChecker::cover_shape(s).spheres.size()), n);
  }
}

TEST(SphereCover, TooLargeIsRefusedFromTheDimensions) {
  const Shape plate = shape(ShapeType::kBox, 70, 70, 0.01);
  EXPECT_GT(SimdChecker::cover_size(plate), 4e7);
  EXPECT_TRUE(armada_test::throws_error_mentioning([&] { SimdChecker::cover_shape(plate); },
                                                   {"attachment", "too large", "4096"}));
  // A needle: a count beyond any integer, still a finite refusal.
  const Shape needle = shape(ShapeType::kCylinder, 1e-300, 500, 0);
  EXPECT_GT(SimdChecker::cover_size(needle), 1e300);
  EXPECT_TRUE(armada_test::throws_error_mentioning([&] { SimdChecker::cover_shape(needle); },
                                                   {"too large", "e+"}));
  try {
    SimdChecker::cover_shape(needle);
  } catch (const Error& e) {
    EXPECT_LT(std::string(e.what()).size(), 200u) << e.what();
  }
}

}  // namespace
}  // namespace armada
