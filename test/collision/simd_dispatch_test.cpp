// Which build of the kernels SimdChecker runs: AVX-512 (16 lanes) where the CPU has it, AVX2
// (8 lanes) elsewhere or when ARMADA_SIMD=avx2 asks; ctest runs test_collision both ways, so
// every other test here covers both builds.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "armada/collision/simd_checker.hpp"
#include "armada/scene/scene_loader.hpp"

namespace armada {
namespace {

TEST(SimdDispatch, KernelsFollowTheCpuUnlessArmadaSimdChooses) {
  const char* env = std::getenv("ARMADA_SIMD");
  const std::string want = env && *env ? env : "auto";
  __builtin_cpu_init();
  const bool cpu_avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512vl");
  const bool avx512 = want == "avx512" || (want == "auto" && cpu_avx512);
  std::printf("[dispatch] ARMADA_SIMD=%s, CPU %s AVX-512\n", want.c_str(),
              cpu_avx512 ? "has" : "lacks");

  SimdChecker checker(load_scene("panda_two"));
  EXPECT_STREQ(checker.isa(), avx512 ? "avx512" : "avx2");
  EXPECT_EQ(checker.lanes(), avx512 ? 16 : 8);
  // Every checker of the process runs the same build.
  SimdChecker other(load_scene("panda_four"));
  EXPECT_STREQ(other.isa(), checker.isa());
}

}  // namespace
}  // namespace armada
