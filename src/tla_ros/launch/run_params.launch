<!-- The run's parameters in one namespace (train.launch: the group's, and with several actor
     groups the learner's and each group's). With config_from (join.launch) the nodes take the
     learner's resolved config from that parameter instead, for group actor_group. -->
<launch>
  <arg name="env"/>
  <arg name="algo"/>
  <arg name="seed"/>
  <arg name="steps"/>
  <arg name="overrides"/>
  <arg name="config_file"/>
  <arg name="run_dir"/>
  <arg name="resume"/>
  <arg name="stall_timeout"/>
  <arg name="mode"/>
  <arg name="updates_per_step"/>
  <arg name="control_rate"/>
  <arg name="time_scale"/>
  <arg name="actor_groups"/>
  <arg name="actor_group"/>
  <arg name="config_from" default=""/>
  <arg name="own" value="$(eval config_from == '')"/>

  <group unless="$(arg own)">
    <param name="config_from" value="$(arg config_from)"/>
    <param name="actor_group" value="$(arg actor_group)"/>
  </group>
  <!-- A resumed run takes its own resolved config, whatever the other arguments say. -->
  <param name="config_file" value="$(arg config_file)" if="$(eval own and not resume)"/>
  <param name="config_file" value="$(arg run_dir)/config.yaml" if="$(eval own and resume)"/>
  <group if="$(eval own and not resume)">
    <param name="env" type="str" value="$(arg env)"/>
    <param name="algo" type="str" value="$(arg algo)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="steps" type="str" value="$(arg steps)"/>
    <param name="config_overrides" type="str" value="$(arg overrides)"/>
    <param name="mode" type="str" value="$(arg mode)"/>
    <group if="$(eval mode == 'async')">
      <param name="updates_per_step" type="str" value="$(arg updates_per_step)"/>
      <param name="control_rate" type="str" value="$(arg control_rate)"/>
      <param name="time_scale" type="str" value="$(arg time_scale)"/>
      <param name="actor_groups" type="str" value="$(arg actor_groups)"/>
      <param name="actor_group" type="str" value="$(arg actor_group)"/>
    </group>
  </group>
  <param name="run_dir" value="$(arg run_dir)"/>
  <param name="resume" value="$(arg resume)"/>
  <param name="stall_timeout" value="$(arg stall_timeout)"/>
</launch>
