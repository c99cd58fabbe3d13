#pragma once
// The safety monitor: every tick, the full collision check (self, environment, robot-robot,
// attachments) of the composite state all arms measure; every contact is recorded with its time
// and the pair of parts.
#include <cstddef>
#include <vector>

#include "armada/collision/checker.hpp"

namespace armada {

struct ContactEvent {
  double time = 0;
  Contact contact;
};

class SafetyMonitor {
 public:
  explicit SafetyMonitor(CollisionChecker& checker) : checker_(checker) {}
  // Checks one composite state at time t; false (and its contacts recorded) when it collides.
  bool check(double t, const double* q);
  const std::vector<ContactEvent>& contacts() const { return contacts_; }
  std::size_t ticks() const { return ticks_; }
  std::size_t contact_ticks() const { return contact_ticks_; }
  // The first kKeptContacts contacts are kept; later ticks are only counted (a long run through an
  // obstacle would otherwise fill memory).
  static constexpr std::size_t kKeptContacts = 1000;

 private:
  CollisionChecker& checker_;
  std::vector<ContactEvent> contacts_;
  std::size_t ticks_ = 0, contact_ticks_ = 0;
};

}  // namespace armada
