# Observation adapter for an InvertedPendulum-v2 controller (deploy.launch): the cart's slide
# joint and the pole's hinge, positions then velocities, named as in the task's MJCF model.
source: joint_state
entries:
  - {joint: slider, field: position}
  - {joint: hinge, field: position}
  - {joint: slider, field: velocity}
  - {joint: hinge, field: velocity}
