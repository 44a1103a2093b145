# Observation adapter for a Pendulum-v1 controller (deploy.launch): the pendulum's one joint,
# its angle from upright as cosine and sine, then its rate. The sim's robot mode publishes the
# joint as "hinge"; rename it to your robot's.
source: joint_state
entries:
  - {joint: hinge, field: position, function: cos}
  - {joint: hinge, field: position, function: sin}
  - {joint: hinge, field: velocity}
