<launch>
  <!-- armada_planner on one scene: a name under config/envs (panda_four, panda_two, ...) or a
       path to a scene YAML file. rviz:=true also opens RViz with config/rviz/armada.rviz
       (RViz falls back to its default layout when that file is absent). -->
  <arg name="scene" default="panda_four"/>
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(find armada)/config/rviz/armada.rviz"/>

  <node name="armada_planner" pkg="armada" type="armada_planner" output="screen" required="true">
    <param name="scene" value="$(arg scene)"/>
  </node>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(arg rviz_config)"/>
</launch>
