<!-- Actor groups joining an asynchronous run's learner from another host: groups group ...
     group+count-1 of the run's actor_groups, with the learner's own config (its resolved_config
     parameter on the master), so no run argument is repeated here. Start the learner first:
       host A: ROS_IP=<A> roslaunch tla_ros train.launch mode:=async actors:=2 actors_here:=1
       host B: ROS_MASTER_URI=http://<A>:11311 ROS_IP=<B> roslaunch tla_ros join.launch group:=1
     The sims end this launch when the learner reports the run complete (docs/multi-machine.md). -->
<launch>
  <arg name="group" doc="the first actor group to run here (1 ... actor_groups-1; actor_0 evaluates)"/>
  <arg name="count" default="1" doc="how many groups to run here"/>
  <arg name="learner_ns" default="tla" doc="the learner's namespace"/>
  <arg name="nodelet" default="true" doc="each group in one nodelet manager (true) or one process per node"/>
  <arg name="required" default="true"/>

  <include file="$(find tla_ros)/launch/actor_groups.launch" pass_all_args="true">
    <arg name="groups" value="$(eval int(group) + int(count))"/>
    <arg name="last" value="$(eval int(group) + int(count) - 1)"/>
    <arg name="config_from" value="/$(arg learner_ns)/resolved_config"/>
    <arg name="ends_launch" value="true"/>
    <arg name="params" value="$(find tla_ros)/launch/run_params.launch"/>
    <!-- The run's arguments, which run_params.launch declares, are not used: the config is the
         learner's (config_from). Set here, they override any given on the command line. -->
    <arg name="env" value=""/> <arg name="algo" value=""/> <arg name="seed" value="0"/> <arg name="steps" value=""/>
    <arg name="overrides" value=""/> <arg name="config_file" value=""/> <arg name="run_dir" value=""/>
    <arg name="stall_timeout" value="5.0"/> <arg name="updates_per_step" value="1"/>
    <arg name="control_rate" value="0"/> <arg name="time_scale" value="1"/>
  </include>
</launch>
