#include "armada/planning/planner.hpp"

#include "armada/common/error.hpp"

namespace armada {

const char* plan_status_name(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSuccess:
      return "success";
    case PlanStatus::kTimedOut:
      return "timed_out";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kInvalidGoal:
      return "invalid_goal";
    case PlanStatus::kInvalidRequest:
      return "invalid_request";
    case PlanStatus::kFailed:
      return "failed";
  }
  return "?";
}

PlanStatus validate_request(CollisionChecker& checker, const PlanRequest& request,
                            std::string& message) {
  const Scene& scene = checker.scene();
  if (!(request.time_budget > 0) || !(request.dt > 0) || !(request.max_velocity > 0)) {
    message = "time budget, dt and max velocity must be positive";
    return PlanStatus::kInvalidRequest;
  }
  struct End {
    const std::vector<double>& q;
    const char* field;
    PlanStatus status;
  };
  for (const End& end : {End{request.start, "start", PlanStatus::kInvalidStart},
                         End{request.goal, "goal", PlanStatus::kInvalidGoal}}) {
    try {
      scene.check_config(end.q.data(), static_cast<int>(end.q.size()), end.field);
    } catch (const Error& e) {
      message = e.what();
      return end.status;
    }
    if (checker.valid(end.q.data())) continue;  // contacts() is slower: only to explain
    const auto contacts = checker.contacts(end.q.data(), false);
    message = std::string(end.field) + " in collision";
    if (!contacts.empty())
      message += std::string(": ") + contact_kind_name(contacts[0].kind) + " " + contacts[0].first +
                 " " + contacts[0].second;
    return end.status;
  }
  return PlanStatus::kSuccess;
}

}  // namespace armada
