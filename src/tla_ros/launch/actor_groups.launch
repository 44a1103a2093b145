<!-- Actor groups group ... last of a run with several (train.launch actors:=N), one namespace
     each (actor_<group>): its own sim, slow_policy, fast_policy and switch, with seed
     seed + group, taking the weights the learner in learner_ns sends and sending it their
     transitions and episodes. Included with pass_all_args: the run's arguments (run_params.launch)
     come from the including file and go on to the group's parameters. Includes itself for the
     next group. -->
<launch>
  <arg name="group"/>
  <arg name="groups"/>
  <arg name="learner_ns"/>
  <arg name="params" doc="run_params.launch"/>
  <arg name="seed"/>
  <arg name="nodelet"/>
  <arg name="required"/>
  <arg name="last" default="$(eval int(groups) - 1)" doc="the last group to run here"/>
  <arg name="config_from" default="" doc="the learner's resolved config (join.launch): the run's arguments are not used"/>
  <arg name="ends_launch" default="false" doc="the sims end this launch when the run is complete, also in a manager (the learner is elsewhere)"/>

  <group ns="actor_$(arg group)">
    <include file="$(arg params)" pass_all_args="true">
      <arg name="seed" value="$(eval int(seed) + int(group))"/>
      <arg name="resume" value="false"/> <arg name="mode" value="async"/>
      <arg name="actor_groups" value="$(arg groups)"/> <arg name="actor_group" value="$(arg group)"/>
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

  <include if="$(eval int(group) &lt; int(last))" pass_all_args="true"
           file="$(find tla_ros)/launch/actor_groups.launch">
    <arg name="group" value="$(eval int(group) + 1)"/>
  </include>
</launch>
