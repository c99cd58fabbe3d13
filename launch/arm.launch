<launch>
  <!-- One arm of a scene in its own namespace (/ROBOT): armada_sim_controller
       (follow_joint_trajectory, joint_states, set_delays) and, with state_publisher, the arm's
       robot_description (scripts/arm_description.py: its URDF with links named ROBOT/LINK under
       "world" at the scene's base pose) and a robot_state_publisher fed by the controller's
       joint_states, so that RViz shows the arm with its meshes. A real arm's driver can take
       the controller's place: the executor needs only follow_joint_trajectory and joint_states. -->
  <arg name="scene"/>
  <arg name="robot"/>
  <arg name="initial_pose" default=""/>
  <arg name="delays" default="none"/>
  <arg name="seed" default="1"/>
  <arg name="rate" default="100"/>
  <arg name="state_publisher" default="true"/>

  <group ns="$(arg robot)">
    <node name="controller" pkg="armada" type="armada_sim_controller" output="screen"
          required="true">
      <param name="scene" value="$(arg scene)"/>
      <param name="robot" value="$(arg robot)"/>
      <param name="initial_pose" type="str" value="$(arg initial_pose)"/>
      <param name="delays" type="str" value="$(arg delays)"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="rate" type="double" value="$(arg rate)"/>
    </node>
    <group if="$(arg state_publisher)">
      <param name="robot_description"
             command="$(dirname)/../scripts/arm_description.py $(arg scene) $(arg robot)"/>
      <node name="robot_state_publisher" pkg="robot_state_publisher"
            type="robot_state_publisher"/>
    </group>
  </group>
</launch>
