#include "support/toy_robot.hpp"

namespace armada_test {

const char* const kToyUrdf = R"(<?xml version="1.0"?>
<robot name="toy">
  <link name="base">
    <collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="upper">
    <collision><origin xyz="0.1 0.2 0.3" rpy="0.4 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
    <collision><origin xyz="-0.1 0 0.05"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <link name="slider">
    <collision><origin xyz="0.05 -0.02 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <link name="wrist">
    <collision><origin xyz="0 0.03 0.07"/><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <link name="tip">
    <collision><origin xyz="0.01 0.02 0.03"/><geometry><sphere radius="0.015"/></geometry></collision>
  </link>
  <link name="side">
    <collision><origin xyz="0 0 0.2"/><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <link name="finger">
    <collision><origin xyz="0.02 0 0.04"/><geometry><sphere radius="0.012"/></geometry></collision>
  </link>
  <link name="twin">
    <collision><origin xyz="0 0.05 0.1"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <link name="twin_tip">
    <collision><origin xyz="0.03 0 0.06"/><geometry><sphere radius="0.015"/></geometry></collision>
  </link>
  <joint name="a0_twin" type="revolute">
    <parent link="base"/><child link="twin"/>
    <origin xyz="-0.2 0.1 0.3"/><axis xyz="0 0.6 0.8"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
    <mimic joint="e_side" multiplier="0.5" offset="-0.1"/>
  </joint>
  <joint name="h_chain" type="revolute">
    <parent link="twin"/><child link="twin_tip"/>
    <origin xyz="0 0.1 0.2" rpy="0.2 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
    <mimic joint="a0_twin" multiplier="-2" offset="0.3"/>
  </joint>
  <joint name="f_finger" type="prismatic">
    <parent link="slider"/><child link="finger"/>
    <origin xyz="0 0.05 0.02" rpy="0 0 0.3"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.5" velocity="1" effort="1"/>
    <mimic joint="b_slide" multiplier="-1.5" offset="0.5"/>
  </joint>
  <joint name="a_shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.5" rpy="0.3 -0.2 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="2" velocity="1.5" effort="1"/>
  </joint>
  <joint name="b_slide" type="prismatic">
    <parent link="upper"/><child link="slider"/>
    <origin xyz="0.2 0 0" rpy="0 0.5 0"/><axis xyz="1 1 0"/>
    <limit lower="0" upper="0.3" velocity="0.5" effort="1"/>
  </joint>
  <joint name="c_wrist" type="continuous">
    <parent link="slider"/><child link="wrist"/>
    <origin xyz="0 0 0.1" rpy="1.0 0.2 -0.3"/><axis xyz="0 0 -1"/>
  </joint>
  <joint name="d_tip" type="fixed">
    <parent link="wrist"/><child link="tip"/>
    <origin xyz="0 0.1 0" rpy="0 0 1"/>
  </joint>
  <joint name="e_side" type="revolute">
    <parent link="base"/><child link="side"/>
    <origin xyz="0.3 0 0.1"/><axis xyz="-1 0 0"/>
    <limit lower="-0.5" upper="0.5" velocity="1" effort="1"/>
  </joint>
</robot>
)";
const char* const kToyEmptySrdf = "<?xml version=\"1.0\"?>\n<robot name=\"toy\"/>\n";

}  // namespace armada_test
