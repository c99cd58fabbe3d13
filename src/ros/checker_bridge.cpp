#include "checker_bridge.hpp"

#include "armada/collision/simd_checker.hpp"

namespace armada_ros {

CheckerBridge::CheckerBridge(armada::Scene scene)
    : checker_(std::make_unique<armada::SimdChecker>(std::move(scene))) {}

CheckerBridge::~CheckerBridge() = default;

const armada::Scene& CheckerBridge::scene() const {
  return checker_->scene();
}

bool CheckerBridge::valid(const std::vector<double>& q) {
  return checker_->valid(q.data());
}

std::vector<ContactFields> CheckerBridge::contacts(const std::vector<double>& q, bool all) {
  std::vector<ContactFields> out;
  for (const armada::Contact& c : checker_->contacts(q.data(), all))
    out.push_back({armada::contact_kind_name(c.kind), c.first, c.second});
  return out;
}

}  // namespace armada_ros
