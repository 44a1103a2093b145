<!-- One node of the graph, as a process (kind:=node) or loaded into the group's manager
     (kind:=nodelet), with at most one private parameter. -->
<launch>
  <arg name="name"/>
  <arg name="class"/>
  <arg name="kind"/>
  <arg name="required" default="true"/>
  <arg name="respawn" default="false"/>
  <arg name="param_name" default=""/>
  <arg name="param_value" default=""/>
  <arg name="is_nodelet" value="$(eval kind == 'nodelet')"/>

  <node if="$(arg is_nodelet)" name="$(arg name)" pkg="nodelet" type="nodelet"
        args="load tla_ros/$(arg class) manager" output="screen" required="$(arg required)">
    <param if="$(eval param_name != '')" name="$(arg param_name)" value="$(arg param_value)"/>
  </node>
  <node unless="$(arg is_nodelet)" name="$(arg name)" pkg="tla_ros" type="$(arg name)" output="screen"
        required="$(arg required)" respawn="$(arg respawn)" respawn_delay="1">
    <param if="$(eval param_name != '')" name="$(arg param_name)" value="$(arg param_value)"/>
  </node>
</launch>
