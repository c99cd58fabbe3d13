#pragma once
// What the executor needs of one arm's controller, and nothing more: send it a timed segment,
// read the arm's measured joint state, stop it. The simulated controller (sim_controller.hpp)
// implements it in the core; the ROS executor implements it over a follow-joint-trajectory
// action and a joint_states topic, so a real arm's controllers can stand in for ours.
#include <string>
#include <vector>

#include "armada/execution/timed_segment.hpp"

namespace armada {

enum class ControllerState {
  kIdle,    // holding still: nothing sent yet, the last segment done, or stopped
  kMoving,  // executing a segment
  kFailed,  // gave up (error() says why); it holds where it is
};

class ArmController {
 public:
  virtual ~ArmController() = default;
  virtual int dof() const = 0;
  // Starts `segment`, replacing any in progress. Its first sample must be where the arm is
  // commanded to stand. False (with `error` set) when the controller refuses it.
  virtual bool send(const TimedSegment& segment, std::string& error) = 0;
  // Holds the arm where it is now and drops the segment.
  virtual void stop() = 0;
  virtual ControllerState state() const = 0;
  virtual std::string error() const = 0;
  // The latest measured joint positions, dof() of them.
  virtual std::vector<double> measured() const = 0;
};

}  // namespace armada
