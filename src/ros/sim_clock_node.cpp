// armada_sim_clock: publishes /clock for ROS simulated time (use_sim_time), advancing ~step
// seconds per publication at ~speedup times real time, the way ROS simulators drive nodes
// faster than real time in tests.
#include <rosgraph_msgs/Clock.h>
#include <ros/ros.h>

#include <chrono>
#include <thread>

int main(int argc, char** argv) {
  ros::init(argc, argv, "armada_sim_clock");
  ros::NodeHandle nh, private_nh("~");
  double step = 0.005, speedup = 1;
  private_nh.param("step", step, 0.005);
  private_nh.param("speedup", speedup, 1.0);
  if (!(step > 0 && step <= 1) || !(speedup > 0 && speedup <= 1000)) {
    ROS_FATAL("armada_sim_clock: ~step must lie in (0, 1] s and ~speedup in (0, 1000]");
    return 1;
  }
  ros::Publisher clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  rosgraph_msgs::Clock now;
  const auto wall_step = std::chrono::duration<double>(step / speedup);
  auto next = std::chrono::steady_clock::now();
  for (long k = 1; ros::ok(); ++k) {
    now.clock = ros::Time(k * step);
    clock.publish(now);
    ros::spinOnce();
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(wall_step);
    std::this_thread::sleep_until(next);
  }
  return 0;
}
