#pragma once
// The node's one authoritative scene, shared by the service thread (which changes it) and the
// worker thread (which plans on snapshots of it). A change is applied to a copy and swapped in
// only when it succeeded, so a refused change leaves the scene as it was.
#include <cstdint>
#include <functional>
#include <mutex>

#include "armada/collision/checker.hpp"
#include "armada/scene/scene.hpp"

namespace armada_ros {

class SharedScene {
 public:
  explicit SharedScene(armada::Scene scene) : scene_(std::move(scene)) {}

  // Runs `change` on a copy; throws what it throws and keeps the old scene then.
  void modify(const std::function<void(armada::Scene&)>& change) {
    std::lock_guard<std::mutex> lock(mutex_);
    armada::Scene next = scene_;
    change(next);
    scene_ = std::move(next);
    ++revision_;
  }
  armada::Scene snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return scene_;
  }
  std::uint64_t revision() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return revision_;
  }
  // Brings a checker's scene up to date; its caches refresh only where versions moved.
  void sync(armada::CollisionChecker& checker, std::uint64_t& seen_revision) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (seen_revision == revision_) return;
    checker.scene() = scene_;
    seen_revision = revision_;
  }

 private:
  mutable std::mutex mutex_;
  armada::Scene scene_;
  std::uint64_t revision_ = 1;
};

}  // namespace armada_ros
