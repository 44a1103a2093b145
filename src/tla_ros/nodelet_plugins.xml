<library path="lib/libtla_nodelets">
  <class name="tla_ros/SimNodelet" type="tla_ros::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>The sim: environments, observations, episode statistics, /clock.</description>
  </class>
  <class name="tla_ros/SlowPolicyNodelet" type="tla_ros::SlowPolicyNodelet" base_class_type="nodelet::Nodelet">
    <description>The slow policy, acting at window starts.</description>
  </class>
  <class name="tla_ros/FastPolicyNodelet" type="tla_ros::FastPolicyNodelet" base_class_type="nodelet::Nodelet">
    <description>The fast policy, acting while the gate is open.</description>
  </class>
  <class name="tla_ros/SwitchNodelet" type="tla_ros::SwitchNodelet" base_class_type="nodelet::Nodelet">
    <description>The gate between the layers (TempoRL: the repetition controller).</description>
  </class>
  <class name="tla_ros/LearnerNodelet" type="tla_ros::LearnerNodelet" base_class_type="nodelet::Nodelet">
    <description>The learner: transitions in, weights out, progress and checkpoints.</description>
  </class>
  <class name="tla_ros/RecorderNodelet" type="tla_ros::RecorderNodelet" base_class_type="nodelet::Nodelet">
    <description>Writes the episode topics to a bag in the run directory.</description>
  </class>
  <class name="tla_ros/RobotBridgeNodelet" type="tla_ros::RobotBridgeNodelet" base_class_type="nodelet::Nodelet">
    <description>A deployed controller's link to a robot: its JointState in, commands out, the watchdog.</description>
  </class>
</library>
