<!-- Run a trained controller on a robot's topics: the slow policy, the switch and the fast policy
     with the run's final weights, and robot_bridge in the sim's place. No learner, no sim.
     roslaunch tla_ros deploy.launch run:=$HOME/.ros/tla_runs/InvertedPendulum-v2-tla-seed0 \
         joint_states:=/joint_states command:=/cart_controller/command
     The robot's sensor_msgs/JointState (or std_msgs/Float64MultiArray, per the adapter's source)
     comes in on joint_states (observation_array); std_msgs/Float64MultiArray commands go out
     on command. /tla/gate and /tla/action show what the controller decides, as in training;
     /tla/deploy/status its counts and latencies. rosservice call /tla/robot/enable false stops
     commanding (the safe action is sent once), true starts it again. -->
<launch>
  <arg name="run" doc="run directory written by train.launch or tla_train"/>
  <arg name="weights" default="$(arg run)/weights" doc="directory holding slow.bin, fast.bin, gate.bin"/>
  <arg name="adapter" default="" doc="observation adapter YAML (default: the shipped config/deploy/ENV.yaml of the run's env)"/>
  <arg name="joint_states" default="/joint_states" doc="the robot's sensor_msgs/JointState topic"/>
  <arg name="observation_array" default="/tla/robot/observation" doc="the robot's Float64MultiArray observation topic (adapter source: array)"/>
  <arg name="command" default="/tla/robot/command" doc="where the std_msgs/Float64MultiArray commands go"/>
  <arg name="observation_timeout" default="0.5" doc="seconds without an observation before the safe action"/>
  <arg name="safe_action" default="zeros" doc="zeros, or hold (the last command)"/>
  <arg name="enabled" default="true" doc="command from the start (false: wait for robot/enable)"/>
  <arg name="ns" default="tla"/>
  <arg name="nodelet" default="true" doc="one nodelet manager (true) or one process per node"/>
  <arg name="required" default="true"/>
  <arg name="overrides" default="" doc="config overrides after the run's (key=value ...)"/>
  <arg name="robot_sim" default="false" doc="also start the sim in its robot mode on these topics, to try the controller"/>
  <arg name="sim_episodes" default="3" doc="with robot_sim: the evaluation episodes it runs (then the launch ends)"/>
  <arg name="time_scale" default="1" doc="with robot_sim: env seconds per wall second"/>

  <!-- each node's caller id: in one manager every nodelet publishes under the manager's -->
  <arg name="bridge_id" value="$(eval 'manager' if nodelet else 'robot_bridge')"/>
  <arg name="slow_id" value="$(eval 'manager' if nodelet else 'slow_policy')"/>
  <arg name="fast_id" value="$(eval 'manager' if nodelet else 'fast_policy')"/>
  <arg name="switch_id" value="$(eval 'manager' if nodelet else 'switch')"/>
  <group ns="$(arg ns)">
    <param name="config_file" value="$(arg run)/config.yaml"/>
    <param name="config_overrides" type="str" value="steps=0 replay_capacity=1 $(arg overrides)"/>
    <param name="deploy_weights_dir" value="$(arg weights)"/>
    <rosparam param="publishers" subst_value="true">{sim: $(arg bridge_id), slow_policy: $(arg slow_id), fast_policy: $(arg fast_id), switch: $(arg switch_id), learner: none}</rosparam>

    <!-- The bridge's parameters, private to it, in either layout. -->
    <group ns="robot_bridge">
      <param name="adapter" value="$(arg adapter)"/>
      <param name="adapter_dir" value="$(find tla_ros)/config/deploy"/>
      <param name="observation_timeout" value="$(arg observation_timeout)"/>
      <param name="safe_action" value="$(arg safe_action)"/>
      <param name="enabled" value="$(arg enabled)"/>
    </group>
    <param name="switch/wait_for_learner" value="false"/>

    <node if="$(arg nodelet)" name="manager" pkg="tla_ros" type="graph_manager" output="screen" required="$(arg required)">
      <param name="num_worker_threads" value="1"/>
      <rosparam param="nodelets">[robot_bridge, slow_policy, fast_policy, switch]</rosparam>
      <remap from="/$(arg ns)/robot/joint_states" to="$(arg joint_states)"/>
      <remap from="/$(arg ns)/robot/observation" to="$(arg observation_array)"/>
      <remap from="/$(arg ns)/robot/command" to="$(arg command)"/>
    </node>
    <group unless="$(arg nodelet)">
      <node name="robot_bridge" pkg="tla_ros" type="robot_bridge" output="screen" required="$(arg required)">
        <remap from="/$(arg ns)/robot/joint_states" to="$(arg joint_states)"/>
        <remap from="/$(arg ns)/robot/observation" to="$(arg observation_array)"/>
        <remap from="/$(arg ns)/robot/command" to="$(arg command)"/>
      </node>
      <node name="slow_policy" pkg="tla_ros" type="slow_policy" output="screen" required="$(arg required)"/>
      <node name="fast_policy" pkg="tla_ros" type="fast_policy" output="screen" required="$(arg required)"/>
      <node name="switch" pkg="tla_ros" type="switch" output="screen" required="$(arg required)"/>
    </group>
  </group>

  <!-- The robot: the run's env on its evaluation start states, in real time (x time_scale). -->
  <group if="$(arg robot_sim)" ns="robot_sim">
    <param name="config_file" value="$(arg run)/config.yaml"/>
    <param name="config_overrides" type="str" value="steps=0 eval_episodes=$(arg sim_episodes) time_scale=$(arg time_scale) $(arg overrides)"/>
    <node name="sim" pkg="tla_ros" type="sim" output="screen" required="true">
      <param name="mode" value="robot"/>
      <param name="new_episode_service" value="/$(arg ns)/robot/new_episode"/>
      <remap from="/robot_sim/robot/joint_states" to="$(arg joint_states)"/>
      <remap from="/robot_sim/robot/command" to="$(arg command)"/>
    </node>
  </group>
</launch>
