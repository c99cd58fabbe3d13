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
    const auto contacts = checker.contacts(end.q.data(), false);
    if (!contacts.empty()) {
      const Contact& c = contacts.front();
      message = std::string(end.field) + " in collision: " + contact_kind_name(c.kind) + " " +
                c.first + " " + c.second;
      return end.status;
    }
  }
  return PlanStatus::kSuccess;
}

}  // namespace armada
