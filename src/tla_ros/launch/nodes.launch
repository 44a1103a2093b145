<!-- The nodes of one actor group (included by train.launch and evaluate.launch inside the
     group's namespace): in one nodelet manager (nodelet:=true, zero-copy messages) or as
     separate processes (nodelet:=false). -->
<launch>
  <arg name="nodelet" default="true"/>
  <arg name="required" default="true"/>
  <arg name="record" default="false"/>
  <arg name="bag_name" default="episodes.bag"/>
  <arg name="weights_dir" default=""/>
  <arg name="wait_for_learner" default="true"/>
  <arg name="worker_threads" default="4"/>
  <arg name="respawn" default="false" doc="restart the learner if it dies (one process per node only)"/>
  <arg name="respawn_learner" value="$(eval respawn and not nodelet)"/>
  <arg name="learner" default="true" doc="run the learner here"/>
  <arg name="actor" default="true" doc="run the actor group (sim, slow_policy, fast_policy, switch) here"/>
  <arg name="learner_ns" default="" doc="with learner:=false: the learner's namespace"/>
  <arg name="actor_groups" default="1" doc="with actor:=false: the groups actor_0 ... that feed the learner"/>
  <!-- each node's caller id: in one manager every nodelet publishes under the manager's -->
  <arg name="caller" value="$(eval 'manager' if nodelet else '')"/>

  <!-- Set at each launch, not kept from an earlier run on the same master: a learner that
       roslaunch restarts finds its count of starts raised, and goes on from a checkpoint. -->
  <group if="$(arg learner)">
    <param name="run_complete" value="false"/>
    <param name="learner/incarnation" value="0"/>
  </group>
  <!-- Who publishes each topic (tla_ros/topic_owners.h). Set at each launch, so an earlier
       launch's stays no longer. -->
  <rosparam if="$(arg nodelet)" param="publishers">{sim: manager, slow_policy: manager, fast_policy: manager, switch: manager, learner: manager}</rosparam>
  <rosparam unless="$(arg nodelet)" param="publishers">{sim: sim, slow_policy: slow_policy, fast_policy: fast_policy, switch: switch, learner: learner}</rosparam>
  <rosparam unless="$(arg learner)" param="publishers/learner" subst_value="true">$(eval '/' + learner_ns + '/' + (caller or 'learner'))</rosparam>
  <group unless="$(arg actor)">
    <rosparam param="publishers/sim" subst_value="true">$(eval str(['/actor_%d/%s' % pair for pair in zip(range(int(actor_groups)), [caller or 'sim'] * int(actor_groups))]))</rosparam>
    <rosparam param="publishers/switch" subst_value="true">$(eval str(['/actor_%d/%s' % pair for pair in zip(range(int(actor_groups)), [caller or 'switch'] * int(actor_groups))]))</rosparam>
  </group>

  <!-- The whole graph in one process (tla_ros/graph_manager): the nodes as nodelets, their
       private parameters under their names; each node's callbacks still run one at a time. -->
  <group if="$(arg nodelet)">
    <param name="learner/weights_dir" value="$(arg weights_dir)"/>
    <param name="switch/wait_for_learner" value="$(arg wait_for_learner)"/>
    <param if="$(arg record)" name="recorder/bag_name" value="$(arg bag_name)"/>
    <node name="manager" pkg="tla_ros" type="graph_manager" output="screen" required="$(arg required)">
      <param name="num_worker_threads" value="$(arg worker_threads)"/>
      <rosparam param="nodelets" subst_value="true">$(eval str((['learner'] if learner else []) + (['sim', 'slow_policy', 'fast_policy', 'switch'] if actor else []) + (['recorder'] if record else [])))</rosparam>
    </node>
  </group>

  <!-- One process per node. -->
  <group unless="$(arg nodelet)">
    <include if="$(arg learner)" file="$(find tla_ros)/launch/one_node.launch">
      <arg name="name" value="learner"/>
      <arg name="required" value="$(eval required and not respawn_learner)"/>
      <arg name="respawn" value="$(arg respawn_learner)"/>
      <arg name="param_name" value="weights_dir"/> <arg name="param_value" value="$(arg weights_dir)"/>
    </include>
    <include if="$(arg actor)" file="$(find tla_ros)/launch/one_node.launch">
      <arg name="name" value="sim"/> <arg name="required" value="$(arg required)"/>
    </include>
    <include if="$(arg actor)" file="$(find tla_ros)/launch/one_node.launch">
      <arg name="name" value="slow_policy"/> <arg name="required" value="$(arg required)"/>
    </include>
    <include if="$(arg actor)" file="$(find tla_ros)/launch/one_node.launch">
      <arg name="name" value="fast_policy"/> <arg name="required" value="$(arg required)"/>
    </include>
    <include if="$(arg actor)" file="$(find tla_ros)/launch/one_node.launch">
      <arg name="name" value="switch"/> <arg name="required" value="$(arg required)"/>
      <arg name="param_name" value="wait_for_learner"/> <arg name="param_value" value="$(arg wait_for_learner)"/>
    </include>
    <include if="$(arg record)" file="$(find tla_ros)/launch/one_node.launch">
      <arg name="name" value="recorder"/> <arg name="required" value="false"/>
      <arg name="param_name" value="bag_name"/> <arg name="param_value" value="$(arg bag_name)"/>
    </include>
  </group>
</launch>
