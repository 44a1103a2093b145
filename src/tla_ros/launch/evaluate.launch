<!-- Evaluate a run directory's final weights through the node graph and print a table.
     roslaunch tla_ros evaluate.launch run:=$HOME/.ros/tla_runs/Pendulum-v1-tla-seed0 episodes:=10 -->
<launch>
  <arg name="run" doc="run directory written by train.launch or tla_train"/>
  <arg name="episodes" default="10" doc="deterministic episodes to run"/>
  <arg name="weights" default="$(arg run)/weights" doc="directory holding slow.bin, fast.bin, gate.bin"/>
  <arg name="record" default="false" doc="write evaluation.bag of the evaluation episodes into the run directory"/>
  <arg name="ns" default="tla"/>

  <group ns="$(arg ns)">
    <param name="config_file" value="$(arg run)/config.yaml"/>
    <param name="config_overrides" type="str" value="steps=0 eval_episodes=$(arg episodes) replay_capacity=1"/>
    <param name="run_dir" value="$(arg run)"/>
    <param name="expected_subscribers" value="4" if="$(arg record)"/>
    <param name="expected_subscribers" value="3" unless="$(arg record)"/>

    <node name="learner" pkg="tla_ros" type="learner" output="screen" required="true">
      <param name="weights_dir" value="$(arg weights)"/>
    </node>
    <node name="sim" pkg="tla_ros" type="sim" output="screen" required="true"/>
    <node name="slow_policy" pkg="tla_ros" type="slow_policy" output="screen" required="true"/>
    <node name="fast_policy" pkg="tla_ros" type="fast_policy" output="screen" required="true"/>
    <node name="switch" pkg="tla_ros" type="switch" output="screen" required="true">
      <param name="wait_for_learner" value="false"/>
    </node>
    <!-- a separate bag, so that the training run's episodes.bag is kept -->
    <node if="$(arg record)" name="recorder" pkg="tla_ros" type="recorder" output="screen">
      <param name="bag_name" value="evaluation.bag"/>
    </node>
  </group>
</launch>
