#pragma once
// The one place where the ROS layer touches the collision checker.
//
// The core's armada::Contact (armada/collision/checker.hpp) and the generated message type
// armada::Contact (armada/Contact.h, from msg/Contact.msg) have the same name in the same
// namespace, so no translation unit can include both. This header includes neither: the
// checker lives behind a pointer and contacts cross over as plain strings (ContactFields).
#include <memory>
#include <string>
#include <vector>

#include "armada/scene/scene.hpp"

namespace armada {
class SimdChecker;
}

namespace armada_ros {

// A core armada::Contact with its kind spelled out ("self", "env", "robot").
struct ContactFields {
  std::string kind, first, second;
};

// Owns one SimdChecker for the node's lifetime.
class CheckerBridge {
 public:
  explicit CheckerBridge(armada::Scene scene);  // throws what the checker throws
  ~CheckerBridge();
  CheckerBridge(const CheckerBridge&) = delete;
  CheckerBridge& operator=(const CheckerBridge&) = delete;

  const armada::Scene& scene() const;
  // q: a composite configuration already checked with Scene::check_config.
  bool valid(const std::vector<double>& q);
  std::vector<ContactFields> contacts(const std::vector<double>& q, bool all);

 private:
  std::unique_ptr<armada::SimdChecker> checker_;
};

}  // namespace armada_ros
