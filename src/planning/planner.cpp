#include "armada/planning/planner.hpp"

#include <algorithm>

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

std::vector<char> moving_robots(const PlanRequest& request, int robot_count) {
  std::vector<char> moving(robot_count, request.robots.empty() ? 1 : 0);
  for (int r : request.robots)
    if (r >= 0 && r < robot_count) moving[r] = 1;
  return moving;
}

void hold_unlisted_at_start(PlanRequest& request, const Scene& scene) {
  const std::vector<char> moving = moving_robots(request, scene.robot_count());
  for (int r = 0; r < scene.robot_count(); ++r) {
    if (moving[r]) continue;
    const auto& sr = scene.robots()[r];
    std::copy(request.start.begin() + sr.offset,
              request.start.begin() + sr.offset + sr.model->dof(),
              request.goal.begin() + sr.offset);
  }
}

PlanStatus validate_request(CollisionChecker& checker, const PlanRequest& request,
                            std::string& message) {
  const Scene& scene = checker.scene();
  if (!(request.time_budget > 0) || !(request.dt > 0) || !(request.max_velocity > 0)) {
    message = "time budget, dt and max velocity must be positive";
    return PlanStatus::kInvalidRequest;
  }
  std::vector<char> listed(scene.robot_count(), 0);
  for (int r : request.robots) {
    if (r < 0 || r >= scene.robot_count()) {
      message = "robots: index " + std::to_string(r) + " out of range (" +
                std::to_string(scene.robot_count()) + " robots)";
      return PlanStatus::kInvalidRequest;
    }
    if (listed[r]++) {
      message = "robots: '" + scene.robots()[r].name + "' listed twice";
      return PlanStatus::kInvalidRequest;
    }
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
  const std::vector<char> moving = moving_robots(request, scene.robot_count());
  for (int r = 0; r < scene.robot_count(); ++r) {
    if (moving[r]) continue;
    const auto& sr = scene.robots()[r];
    if (!std::equal(request.start.begin() + sr.offset,
                    request.start.begin() + sr.offset + sr.model->dof(),
                    request.goal.begin() + sr.offset)) {
      message = "goal: robot '" + sr.name +
                "' does not move (not in robots) but its goal differs from its start";
      return PlanStatus::kInvalidGoal;
    }
  }
  return PlanStatus::kSuccess;
}

}  // namespace armada
