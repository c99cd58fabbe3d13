<launch>
  <!-- armada demo: the whole pipeline on one scene. execute:=true (the default): planner,
       executor and one simulated controller per arm (launch/execution.launch; `robots` names
       the scene's robots), and scripts/demo_client.py plans from where the arms stand (the
       start pose) to the goal pose, shortcuts with DTS, builds the temporal plan graph and
       executes it under the delay model `delays`, printing the figures. execute:=false: the
       planner alone, and the client plans between two named poses and animates the trajectory
       on /demo_client/trajectory_markers. The launch ends when the client does (required).
       task:=NAME|PATH (with execute): the client plans that assembly task instead (~plan_task,
       with tpg_shortcut_time s of TPG shortcutting; the arms start at start_pose, the task's
       home) and executes its multi-modal graph with its parts. sim_time:=true with speedup:=X
       runs on ROS simulated time X times faster than real time.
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
  <arg name="execute" default="true"/>
  <arg name="robots" default="panda0,panda1,panda2,panda3"/>
  <arg name="delays" default="mild"/>
  <arg name="delay_seed" default="1"/>
  <arg name="task" default=""/>
  <arg name="tpg_shortcut_time" default="1.0"/>
  <arg name="sim_time" default="false"/>
  <arg name="speedup" default="1"/>

  <include unless="$(arg execute)" file="$(dirname)/planner.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="rviz" value="false"/>
  </include>
  <include if="$(arg execute)" file="$(dirname)/execution.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="initial_pose" value="$(arg start_pose)"/>
    <arg name="sim_time" value="$(arg sim_time)"/>
    <arg name="speedup" value="$(arg speedup)"/>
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
    <param name="execute" type="bool" value="$(arg execute)"/>
    <param name="delays" type="str" value="$(arg delays)"/>
    <param name="delay_seed" type="int" value="$(arg delay_seed)"/>
    <param name="task" type="str" value="$(arg task)"/>
    <param name="tpg_shortcut_time" type="double" value="$(arg tpg_shortcut_time)"/>
    <!-- With RViz, start the animation once RViz has subscribed (at most 20 s). -->
    <param if="$(arg rviz)" name="wait_for_subscriber" type="double" value="20"/>
  </node>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" required="true"
        args="-d $(dirname)/../config/rviz/armada.rviz"/>
</launch>
