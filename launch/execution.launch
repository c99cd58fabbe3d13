<launch>
  <!-- Planning and execution on one scene: armada_planner, armada_executor and one simulated
       controller per robot (launch/arm.launch, in namespace /ROBOT). roslaunch cannot read the
       scene, so `robots` names its robots in scene order (up to four; scripts/armada demo
       fills it in). sim_time:=true runs everything on ROS simulated time from
       armada_sim_clock, `speedup` times faster than real time (tests do). -->
  <arg name="scene" default="panda_two"/>
  <arg name="robots" default="panda0,panda1"/>
  <arg name="initial_pose" default=""/>
  <arg name="delays" default="none"/>
  <arg name="seed" default="1"/>
  <arg name="state_publishers" default="true"/>
  <arg name="rviz" default="false"/>
  <arg name="sim_time" default="false"/>
  <arg name="speedup" default="1"/>

  <param name="/use_sim_time" value="$(arg sim_time)"/>
  <node if="$(arg sim_time)" name="armada_sim_clock" pkg="armada" type="armada_sim_clock">
    <param name="speedup" type="double" value="$(arg speedup)"/>
  </node>

  <include file="$(dirname)/planner.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="rviz" value="false"/>
  </include>

  <node name="armada_executor" pkg="armada" type="armada_executor" output="screen"
        required="true">
    <param name="scene" value="$(arg scene)"/>
  </node>

  <!-- arm k of `robots`, when there is one -->
  <include if="$(eval len(arg('robots').split(',')) > 0)" file="$(dirname)/arm.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="robot" value="$(eval (arg('robots').split(',') + ['', '', '', ''])[0])"/>
    <arg name="initial_pose" value="$(arg initial_pose)"/>
    <arg name="delays" value="$(arg delays)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="state_publisher" value="$(arg state_publishers)"/>
  </include>
  <include if="$(eval len(arg('robots').split(',')) > 1)" file="$(dirname)/arm.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="robot" value="$(eval (arg('robots').split(',') + ['', '', '', ''])[1])"/>
    <arg name="initial_pose" value="$(arg initial_pose)"/>
    <arg name="delays" value="$(arg delays)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="state_publisher" value="$(arg state_publishers)"/>
  </include>
  <include if="$(eval len(arg('robots').split(',')) > 2)" file="$(dirname)/arm.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="robot" value="$(eval (arg('robots').split(',') + ['', '', '', ''])[2])"/>
    <arg name="initial_pose" value="$(arg initial_pose)"/>
    <arg name="delays" value="$(arg delays)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="state_publisher" value="$(arg state_publishers)"/>
  </include>
  <include if="$(eval len(arg('robots').split(',')) > 3)" file="$(dirname)/arm.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="robot" value="$(eval (arg('robots').split(',') + ['', '', '', ''])[3])"/>
    <arg name="initial_pose" value="$(arg initial_pose)"/>
    <arg name="delays" value="$(arg delays)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="state_publisher" value="$(arg state_publishers)"/>
  </include>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz"
        args="-d $(dirname)/../config/rviz/armada.rviz"/>
</launch>
