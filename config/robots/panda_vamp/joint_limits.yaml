# Joint acceleration limits for the Panda, in MoveIt's joint_limits.yaml schema (rad/s^2).
# Source: the maximum joint accelerations of Franka Emika's Panda datasheet, the same standard
# as the URDF's velocity limits (the drives' ratings). A deployment that wants margin lowers
# them here (MoveIt's Panda configuration keeps a quarter: 3.75, 1.875, 2.5, 3.125, 3.75, 5, 5).
# Velocities come from the URDF's <limit velocity>; a max_velocity here may only lower them.
joint_limits:
  panda_joint1: {has_acceleration_limits: true, max_acceleration: 15.0}
  panda_joint2: {has_acceleration_limits: true, max_acceleration: 7.5}
  panda_joint3: {has_acceleration_limits: true, max_acceleration: 10.0}
  panda_joint4: {has_acceleration_limits: true, max_acceleration: 12.5}
  panda_joint5: {has_acceleration_limits: true, max_acceleration: 15.0}
  panda_joint6: {has_acceleration_limits: true, max_acceleration: 20.0}
  panda_joint7: {has_acceleration_limits: true, max_acceleration: 20.0}
