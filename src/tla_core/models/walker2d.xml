<!-- Walker2d: a planar biped (torso and two legs of thigh, leg, foot) on a slide-x / slide-z /
     hinge root, written for this project from the published specification in local
     coordinates: RK4 at 0.002 s, joint armature 0.01 and damping 0.1, capsule radii 0.05 / 0.05 /
     0.04 / 0.06, torso from z 1.45 to 1.05, thigh to 0.6, leg to 0.1, feet from x 0 to 0.2,
     joint ranges thigh and leg [-150, 0], foot [-45, 45] degrees, six motors gear 100 in [-1, 1];
     the left foot grips harder (friction 1.9). -->
<mujoco model="walker2d">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.002" integrator="RK4"/>
  <default>
    <joint limited="true" armature="0.01" damping="0.1"/>
    <geom contype="1" conaffinity="0" condim="3" density="1000" friction="0.7 0.1 0.1" rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="100"/>
  </default>
  <worldbody>
    <light directional="true" pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" conaffinity="1" condim="3" friction="0.9 0.1 0.1" size="40 40 40"
          rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 0">
      <joint name="rootx" type="slide" axis="1 0 0" pos="0 0 0" limited="false" armature="0" damping="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" pos="0 0 0" ref="1.25" limited="false" armature="0" damping="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" pos="0 0 1.25" limited="false" armature="0" damping="0"/>
      <geom name="torso" type="capsule" size="0.05" fromto="0 0 1.45  0 0 1.05" friction="0.9"/>
      <body name="thigh" pos="0 0 1.05">
        <joint name="thigh_joint" type="hinge" axis="0 -1 0" pos="0 0 0" range="-150 0"/>
        <geom name="thigh" type="capsule" size="0.05" fromto="0 0 0  0 0 -0.45"/>
        <body name="leg" pos="0 0 -0.45">
          <joint name="leg_joint" type="hinge" axis="0 -1 0" pos="0 0 0" range="-150 0"/>
          <geom name="leg" type="capsule" size="0.04" fromto="0 0 0  0 0 -0.5"/>
          <body name="foot" pos="0 0 -0.5">
            <joint name="foot_joint" type="hinge" axis="0 -1 0" pos="0 0 0" range="-45 45"/>
            <geom name="foot" type="capsule" size="0.06" fromto="0 0 0  0.2 0 0" friction="0.9"/>
          </body>
        </body>
      </body>
      <body name="thigh_left" pos="0 0 1.05">
        <joint name="thigh_left_joint" type="hinge" axis="0 -1 0" pos="0 0 0" range="-150 0"/>
        <geom name="thigh_left" type="capsule" size="0.05" fromto="0 0 0  0 0 -0.45" rgba="0.7 0.3 0.6 1"/>
        <body name="leg_left" pos="0 0 -0.45">
          <joint name="leg_left_joint" type="hinge" axis="0 -1 0" pos="0 0 0" range="-150 0"/>
          <geom name="leg_left" type="capsule" size="0.04" fromto="0 0 0  0 0 -0.5" rgba="0.7 0.3 0.6 1"/>
          <body name="foot_left" pos="0 0 -0.5">
            <joint name="foot_left_joint" type="hinge" axis="0 -1 0" pos="0 0 0" range="-45 45"/>
            <geom name="foot_left" type="capsule" size="0.06" fromto="0 0 0  0.2 0 0" friction="1.9"
                  rgba="0.7 0.3 0.6 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="thigh" joint="thigh_joint"/>
    <motor name="leg" joint="leg_joint"/>
    <motor name="foot" joint="foot_joint"/>
    <motor name="thigh_left" joint="thigh_left_joint"/>
    <motor name="leg_left" joint="leg_left_joint"/>
    <motor name="foot_left" joint="foot_left_joint"/>
  </actuator>
</mujoco>
