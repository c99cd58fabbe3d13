#include "armada/collision/checker.hpp"

namespace armada {

const char* contact_kind_name(ContactKind k) {
  switch (k) {
    case ContactKind::kSelf:
      return "self";
    case ContactKind::kEnvironment:
      return "env";
    case ContactKind::kRobot:
      return "robot";
  }
  return "?";
}

}  // namespace armada
