<!-- One node of the graph as its own process (nodes.launch nodelet:=false), with at most one
     private parameter. -->
<launch>
  <arg name="name"/>
  <arg name="required" default="true"/>
  <arg name="respawn" default="false"/>
  <arg name="param_name" default=""/>
  <arg name="param_value" default=""/>

  <node name="$(arg name)" pkg="tla_ros" type="$(arg name)" output="screen"
        required="$(arg required)" respawn="$(arg respawn)" respawn_delay="1">
    <param if="$(eval param_name != '')" name="$(arg param_name)" value="$(arg param_value)"/>
  </node>
</launch>
