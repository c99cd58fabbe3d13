// SimdChecker: the public face of the kernels, and the choice between their builds. The core
// library carries them built for AVX2 (8 lanes). Where the CPU runs AVX-512, the same kernels
// built for 16 lanes come from a plugin beside the library, loaded at first use: a binary built
// here still runs on an AVX2-only machine, where the plugin is never opened. ARMADA_SIMD=avx2
// or avx512 forces one build (tests run both).
#include <dlfcn.h>

#include <cstdlib>
#include <string>

#include "armada/collision/simd_checker.hpp"
#include "armada/common/error.hpp"
#include "simd_kernel.hpp"

namespace armada {
namespace {

using Create = collision::SimdKernel* (*)(const Scene*, std::size_t);

struct KernelBuild {
  Create create = nullptr;  // null: the core library's own (AVX2) build
  const char* isa = "avx2";
  bool forced = false;  // by ARMADA_SIMD
};

bool cpu_runs_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
}

// The plugin lives in the directory of the library holding this code.
std::string plugin_path() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&cpu_runs_avx512), &info) || !info.dli_fname) return "";
  const std::string self = info.dli_fname;
  const auto slash = self.rfind('/');
  return (slash == std::string::npos ? std::string(".") : self.substr(0, slash)) +
         "/libarmada_simd_avx512.so";
}

KernelBuild choose_build() {
  const char* env = std::getenv("ARMADA_SIMD");
  const std::string want = env && *env ? env : "auto";
  if (want != "auto" && want != "avx2" && want != "avx512")
    throw Error("ARMADA_SIMD", want, "expected avx2, avx512 or auto");
  if (want == "avx2") return {};
  if (!cpu_runs_avx512()) {
    if (want == "avx512") throw Error("ARMADA_SIMD", want, "this CPU lacks AVX-512 (F, DQ, VL)");
    return {};
  }
  const std::string path = plugin_path();
  // RTLD_LOCAL: nothing outside the plugin ever binds to its (AVX-512) code.
  void* plugin = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  const auto create =
      plugin ? reinterpret_cast<Create>(dlsym(plugin, "armada_simd_kernel_create")) : nullptr;
  if (!create) {
    const char* why = dlerror();
    if (want == "avx512")
      throw Error(path, "", std::string("cannot load the AVX-512 kernels: ") + (why ? why : "?"));
    return {};  // auto: the AVX2 kernels still work
  }
  return {create, "avx512", want == "avx512"};
}

const KernelBuild& kernel_build() {
  static const KernelBuild build = choose_build();
  return build;
}

}  // namespace

SimdChecker::SimdChecker(Scene scene) : CollisionChecker(std::move(scene)) {
  const KernelBuild& build = kernel_build();
  if (build.create) {
    kernel_.reset(build.create(&this->scene(), collision::layout_fingerprint()));
    if (kernel_) {
      isa_ = build.isa;
      return;
    }
    // A plugin left over from other sources: its types differ from the core's.
    if (build.forced)
      throw Error("ARMADA_SIMD", "avx512", "the AVX-512 plugin does not match this build");
  }
  kernel_ = collision::make_simd_kernel(this->scene());
}

SimdChecker::~SimdChecker() = default;

int SimdChecker::lanes() const {
  return kernel_->lanes();
}
bool SimdChecker::valid(const double* q) {
  return kernel_->valid(q);
}
bool SimdChecker::valid_batch(const double* qs, std::size_t count) {
  return kernel_->valid_batch(qs, count);
}
bool SimdChecker::discrete_motion_valid(const double* a, const double* b) {
  return kernel_->motion_valid(a, b, resolution());
}
void SimdChecker::inflate(const BodyMargins* margins) {
  kernel_->inflate(margins);
}
bool SimdChecker::robot_valid(int robot, const double* q) {
  return kernel_->robot_valid(robot, q);
}
bool SimdChecker::robot_valid_batch(int robot, const double* qs, std::size_t count) {
  return kernel_->robot_valid_batch(robot, qs, count);
}
bool SimdChecker::discrete_robot_motion_valid(int robot, const double* a, const double* b) {
  return kernel_->robot_motion_valid(robot, a, b, resolution());
}
std::vector<char> SimdChecker::colliding_pairs(const double* qs, std::size_t count,
                                               const std::vector<RobotPair>& pairs) {
  return kernel_->colliding_pairs(qs, count, pairs);
}
bool SimdChecker::robot_valid_against(int robot, const double* qs, std::size_t count,
                                      const double* others, bool with_self_and_env) {
  return kernel_->robot_valid_against(robot, qs, count, others, with_self_and_env);
}
bool SimdChecker::groups_collide(int a, const double* qa, std::size_t na, int b,
                                 const double* qb, std::size_t nb) {
  return kernel_->groups_collide(a, qa, na, b, qb, nb);
}
std::vector<Contact> SimdChecker::contacts(const double* q, bool all) {
  return kernel_->contacts(q, all);
}
std::vector<Eigen::Vector4d> SimdChecker::robot_spheres(int robot, const double* q) {
  return kernel_->robot_spheres(robot, q);
}

}  // namespace armada
