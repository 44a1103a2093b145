<!-- Evaluate a run directory's final weights through the node graph and print a table.
     roslaunch tla_ros evaluate.launch run:=$HOME/.ros/tla_runs/Pendulum-v1-tla-seed0 episodes:=10 -->
<launch>
  <arg name="run" doc="run directory written by train.launch or tla_train"/>
  <arg name="episodes" default="10" doc="deterministic episodes to run"/>
  <arg name="weights" default="$(arg run)/weights" doc="directory holding slow.bin, fast.bin, gate.bin"/>
  <arg name="eval_gate" default="learned" doc="learned, or open / closed to run TLA's fast / slow layer alone (writes evaluation_gate_open.txt / evaluation_gate_closed.txt)"/>
  <arg name="record" default="false" doc="write evaluation.bag of the evaluation episodes into the run directory"/>
  <arg name="ns" default="tla"/>
  <arg name="nodelet" default="true" doc="one nodelet manager (true) or one process per node"/>

  <group ns="$(arg ns)">
    <param name="config_file" value="$(arg run)/config.yaml"/>
    <param name="config_overrides" type="str" value="steps=0 eval_episodes=$(arg episodes) replay_capacity=1 eval_gate=$(arg eval_gate)"/>
    <param name="run_dir" value="$(arg run)"/>
    <!-- the nodes the sim waits for before the first observation -->
    <param name="ready_nodes" value="slow_policy fast_policy switch learner recorder" if="$(arg record)"/>
    <param name="ready_nodes" value="slow_policy fast_policy switch learner" unless="$(arg record)"/>

    <!-- the recorder writes a separate bag, so that the training run's episodes.bag is kept -->
    <include file="$(find tla_ros)/launch/nodes.launch">
      <arg name="nodelet" value="$(arg nodelet)"/>
      <arg name="record" value="$(arg record)"/>
      <arg name="bag_name" value="evaluation.bag"/>
      <arg name="weights_dir" value="$(arg weights)"/>
      <arg name="wait_for_learner" value="false"/>
    </include>
  </group>
</launch>
