<!-- Actor groups group ... groups-1 of a run with several (train.launch actors:=N), one
     namespace each (actor_<group>): its own sim, slow_policy, fast_policy and switch, with seed
     seed + group, taking the weights the learner in learner_ns sends and sending it their
     transitions and episodes. Includes itself for the next group. -->
<launch>
  <arg name="group"/>
  <arg name="groups"/>
  <arg name="learner_ns"/>
  <arg name="params"/>
  <arg name="env"/> <arg name="algo"/> <arg name="seed"/> <arg name="steps"/> <arg name="overrides"/>
  <arg name="config_file"/> <arg name="run_dir"/> <arg name="stall_timeout"/>
  <arg name="updates_per_step"/> <arg name="control_rate"/> <arg name="time_scale"/>
  <arg name="nodelet"/> <arg name="required"/>
  <arg name="last" default="$(eval int(groups) - 1)" doc="the last group to run here"/>
  <arg name="config_from" default="" doc="the learner's resolved config (join.launch): the run's arguments above are not used"/>
  <arg name="ends_launch" default="false" doc="the sims end this launch when the run is complete, also in a manager (the learner is elsewhere)"/>

  <group ns="actor_$(arg group)">
    <include file="$(arg params)">
      <arg name="env" value="$(arg env)"/> <arg name="algo" value="$(arg algo)"/>
      <arg name="seed" value="$(eval int(seed) + int(group))"/>
      <arg name="steps" value="$(arg steps)"/> <arg name="overrides" value="$(arg overrides)"/>
      <arg name="config_file" value="$(arg config_file)"/> <arg name="run_dir" value="$(arg run_dir)"/>
      <arg name="resume" value="false"/> <arg name="stall_timeout" value="$(arg stall_timeout)"/>
      <arg name="mode" value="async"/> <arg name="updates_per_step" value="$(arg updates_per_step)"/>
      <arg name="control_rate" value="$(arg control_rate)"/> <arg name="time_scale" value="$(arg time_scale)"/>
      <arg name="actor_groups" value="$(arg groups)"/> <arg name="actor_group" value="$(arg group)"/>
      <arg name="config_from" value="$(arg config_from)"/>
    </include>
    <param if="$(arg ends_launch)" name="sim/ends_launch" value="true"/>
    <param name="ready_nodes" value="slow_policy fast_policy switch"/>
    <remap from="weights/slow" to="/$(arg learner_ns)/weights/slow"/>
    <remap from="weights/fast" to="/$(arg learner_ns)/weights/fast"/>
    <remap from="weights/gate" to="/$(arg learner_ns)/weights/gate"/>
    <remap from="learner/status" to="/$(arg learner_ns)/learner/status"/>
    <include file="$(find tla_ros)/launch/nodes.launch">
      <arg name="nodelet" value="$(arg nodelet)"/>
      <arg name="required" value="$(arg required)"/>
      <arg name="learner" value="false"/>
      <arg name="learner_ns" value="$(arg learner_ns)"/>
    </include>
  </group>

  <include if="$(eval int(group) &lt; int(last))" file="$(find tla_ros)/launch/actor_groups.launch">
    <arg name="group" value="$(eval int(group) + 1)"/> <arg name="groups" value="$(arg groups)"/>
    <arg name="learner_ns" value="$(arg learner_ns)"/> <arg name="params" value="$(arg params)"/>
    <arg name="env" value="$(arg env)"/> <arg name="algo" value="$(arg algo)"/> <arg name="seed" value="$(arg seed)"/>
    <arg name="steps" value="$(arg steps)"/> <arg name="overrides" value="$(arg overrides)"/>
    <arg name="config_file" value="$(arg config_file)"/> <arg name="run_dir" value="$(arg run_dir)"/>
    <arg name="stall_timeout" value="$(arg stall_timeout)"/>
    <arg name="updates_per_step" value="$(arg updates_per_step)"/>
    <arg name="control_rate" value="$(arg control_rate)"/> <arg name="time_scale" value="$(arg time_scale)"/>
    <arg name="nodelet" value="$(arg nodelet)"/> <arg name="required" value="$(arg required)"/>
    <arg name="last" value="$(arg last)"/> <arg name="config_from" value="$(arg config_from)"/>
    <arg name="ends_launch" value="$(arg ends_launch)"/>
  </include>
</launch>
