<launch>
  <!-- armada demo: the planner node on one scene plus scripts/demo_client.py, which plans between
       two named poses (default: the first two of the scene's pose file that work), shortcuts
       with DTS, prints the figures and animates the trajectory on
       /demo_client/trajectory_markers; the launch ends when the client does (required).
       rviz:=true also opens RViz with config/rviz/armada.rviz (closing it ends the launch).
       Give roslaunch this file's full path (see README). -->
  <arg name="scene" default="panda_four"/>
  <arg name="rviz" default="false"/>
  <arg name="start_pose" default=""/>
  <arg name="goal_pose" default=""/>
  <arg name="planner" default="rrt"/>
  <arg name="time_budget" default="10"/>
  <arg name="shortcut_time" default="1.0"/>
  <arg name="seed" default="0"/>
  <!-- loops: times the animation plays (0 = until the launch is stopped). -->
  <arg name="loops" default="1"/>
  <arg name="animate" default="true"/>
  <!-- status_file: the client writes its exit status there (roslaunch does not return it). -->
  <arg name="status_file" default=""/>

  <include file="$(dirname)/planner.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="rviz" value="false"/>
  </include>

  <node name="demo_client" pkg="armada" type="demo_client.py" output="screen" required="true">
    <param name="planner_ns" value="/armada_planner"/>
    <param name="start_pose" type="str" value="$(arg start_pose)"/>
    <param name="goal_pose" type="str" value="$(arg goal_pose)"/>
    <param name="planner" type="str" value="$(arg planner)"/>
    <param name="time_budget" type="double" value="$(arg time_budget)"/>
    <param name="shortcut_time" type="double" value="$(arg shortcut_time)"/>
    <param name="seed" type="int" value="$(arg seed)"/>
    <param name="loops" type="int" value="$(arg loops)"/>
    <param name="animate" type="bool" value="$(arg animate)"/>
    <param name="status_file" type="str" value="$(arg status_file)"/>
    <!-- With RViz, start the animation once RViz has subscribed (at most 20 s). -->
    <param if="$(arg rviz)" name="wait_for_subscriber" type="double" value="20"/>
  </node>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" required="true"
        args="-d $(dirname)/../config/rviz/armada.rviz"/>
</launch>
