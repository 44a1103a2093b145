# Observation adapter for a MountainCarContinuous-v0 controller (deploy.launch): the car's
# position along the valley and its velocity (the sim's robot mode names the joint "car").
source: joint_state
entries:
  - {joint: car, field: position}
  - {joint: car, field: velocity}
