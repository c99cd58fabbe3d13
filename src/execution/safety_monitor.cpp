#include "armada/execution/safety_monitor.hpp"

namespace armada {

bool SafetyMonitor::check(double t, const double* q) {
  ++ticks_;
  if (checker_.valid(q)) return true;
  ++contact_ticks_;
  for (const Contact& c : checker_.contacts(q, true)) {
    if (contacts_.size() >= kKeptContacts) break;
    contacts_.push_back({t, c});
  }
  return false;
}

}  // namespace armada
