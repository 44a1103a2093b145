<!-- Train an agent through the node graph (sync mode: bit for bit the in-process trainer).
     roslaunch tla_ros train.launch env:=Pendulum-v1 algo:=tla seed:=0 record:=true -->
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
  <arg name="respawn" default="true" doc="with nodelet:=false: restart the learner if it dies; it goes on from the newest checkpoint"/>
  <arg name="stall_timeout" default="5.0" doc="seconds a node waits for its next input before it warns (the sim then sends its observation again)"/>

  <group ns="$(arg ns)">
    <!-- A resumed run takes its own resolved config, whatever the other arguments say. -->
    <param name="config_file" value="$(arg config_file)" unless="$(arg resume)"/>
    <param name="config_file" value="$(arg run_dir)/config.yaml" if="$(arg resume)"/>
    <group unless="$(arg resume)">
      <param name="env" type="str" value="$(arg env)"/>
      <param name="algo" type="str" value="$(arg algo)"/>
      <param name="seed" type="str" value="$(arg seed)"/>
      <param name="steps" type="str" value="$(arg steps)"/>
      <param name="config_overrides" type="str" value="$(arg overrides)"/>
    </group>
    <param name="run_dir" value="$(arg run_dir)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="stall_timeout" value="$(arg stall_timeout)"/>
    <!-- the nodes the sim waits for before the first observation -->
    <param name="ready_nodes" value="slow_policy fast_policy switch learner recorder" if="$(arg record)"/>
    <param name="ready_nodes" value="slow_policy fast_policy switch learner" unless="$(arg record)"/>

    <include file="$(find tla_ros)/launch/nodes.launch">
      <arg name="nodelet" value="$(arg nodelet)"/>
      <arg name="required" value="$(arg required)"/>
      <arg name="record" value="$(arg record)"/>
      <arg name="respawn" value="$(arg respawn)"/>
    </include>
  </group>
</launch>
