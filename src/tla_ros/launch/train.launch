<!-- Train an agent through the node graph (sync mode: bit for bit the in-process trainer).
     roslaunch tla_ros train.launch env:=Pendulum-v1 algo:=tla seed:=0 record:=true
     roslaunch tla_ros train.launch mode:=async time_scale:=10 actors:=2 -->
<launch>
  <arg name="env" default="Pendulum-v1" doc="environment name"/>
  <arg name="algo" default="tla" doc="algorithm: tla, td3 (fast policy alone), td3_ea (slow policy alone, repeating tau steps), temporl (fast policy + learned repetition); gridworlds: q, q_ea or tla_tabular"/>
  <arg name="seed" default="0" doc="run seed"/>
  <arg name="steps" default="" doc="training steps (default: the env config's)"/>
  <arg name="record" default="false" doc="write a rosbag of the episode topics into the run directory"/>
  <arg name="overrides" default="" doc="config overrides: 'batch_size=128 slow_period=3'"/>
  <arg name="config_file" default="$(find tla_ros)/config/$(arg env).yaml" doc="YAML config of the run"/>
  <arg name="run_dir" default="$(env HOME)/.ros/tla_runs/$(arg env)-$(arg algo)-seed$(arg seed)" doc="where results go"/>
  <arg name="ns" default="tla" doc="namespace of the actor group"/>
  <arg name="required" default="true" doc="end the launch when a node of the graph stops"/>
  <arg name="nodelet" default="true" doc="run the graph in one nodelet manager (zero-copy messages); false: one process per node"/>
  <arg name="resume" default="false" doc="go on from run_dir's newest checkpoint, with the run's own config.yaml (the config arguments are not used); a run without a checkpoint starts from the beginning"/>
  <arg name="respawn" default="true" doc="with nodelet:=false: restart the learner if it dies; it goes on from the newest checkpoint (sync: with the graph sent back there; async: with the sims where they are)"/>
  <arg name="stall_timeout" default="5.0" doc="seconds a node waits for its next input before it warns (the sim then sends its observation again)"/>

  <arg name="mode" default="sync" doc="sync: lock-step, bit for bit tla_train; async: the sim steps on the wall clock at control_rate x time_scale and never waits, the learner updates apart (not deterministic; a restarted learner goes on from its checkpoint with the sims where they are, resume:=true is sync's)"/>
  <arg name="updates_per_step" default="1" doc="async: the learner's cap, updates per training step (the update-to-data ratio)"/>
  <arg name="control_rate" default="0" doc="async: env steps per second of env time (0: the env's own, 1/dt)"/>
  <arg name="time_scale" default="1" doc="async: env seconds per wall second (10: ten times real time)"/>
  <arg name="actors" default="1" doc="async: actor groups (sim, slow, fast, switch) feeding one learner; with more than one they run in the namespaces actor_0 ... with seeds seed+i, the learner in ns, and actor_0 evaluates"/>
  <arg name="actors_here" default="$(arg actors)" doc="async: the actor groups this launch starts, from actor_0; the others join from other hosts (join.launch)"/>
  <arg name="params" value="$(find tla_ros)/launch/run_params.launch"/>

  <group ns="$(arg ns)">
    <!-- Every argument above reaches the run's parameters; the included files' own arguments are
         set here, so that one given on the command line does not reach them. -->
    <include file="$(arg params)" pass_all_args="true">
      <arg name="actor_groups" value="$(arg actors)"/> <arg name="actor_group" value="0"/>
      <arg name="config_from" value=""/>
    </include>
    <!-- the nodes the sim waits for before the first observation -->
    <param name="ready_nodes" value="slow_policy fast_policy switch learner recorder" if="$(arg record)"/>
    <param name="ready_nodes" value="slow_policy fast_policy switch learner" unless="$(arg record)"/>

    <include file="$(find tla_ros)/launch/nodes.launch">
      <arg name="nodelet" value="$(arg nodelet)"/>
      <arg name="required" value="$(arg required)"/>
      <arg name="record" value="$(arg record)"/>
      <arg name="respawn" value="$(arg respawn)"/>
      <arg name="actor" value="$(eval int(actors) == 1)"/>
      <arg name="actor_groups" value="$(arg actors)"/>
    </include>
  </group>

  <!-- Several actor groups: actor_0 ... actor_{N-1}, each its own graph, the learner's weights
       and status theirs. -->
  <include if="$(eval int(actors) > 1 and int(actors_here) > 0)" pass_all_args="true"
           file="$(find tla_ros)/launch/actor_groups.launch">
    <arg name="group" value="0"/> <arg name="groups" value="$(arg actors)"/> <arg name="learner_ns" value="$(arg ns)"/>
    <arg name="last" value="$(eval int(actors_here) - 1)"/>
    <arg name="config_from" value=""/> <arg name="ends_launch" value="false"/>
  </include>
</launch>
