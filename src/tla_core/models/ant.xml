<!-- Ant: a sphere torso on a free joint with four two-segment legs, written for this project
     from the published specification: RK4 at 0.01 s, geom density 5, torso radius 0.25 at
     height 0.75, leg capsules of radius 0.08 (hip segment 0.2·(1, 1), thigh 0.2·(1, 1), shin
     0.4·(1, 1) in each leg's diagonal direction), hips in [-30, 30] degrees, ankles 30..70 degrees
     away from the body, joint armature 1 and damping 1, eight motors gear 150 in [-1, 1]
     (order: back-right hip and ankle, front-left, front-right, back-left). The four legs are
     identical up to their direction and ankle range. -->
<mujoco model="ant">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.01" integrator="RK4"/>
  <default>
    <joint limited="true" armature="1" damping="1"/>
    <geom contype="1" conaffinity="0" condim="3" density="5.0" friction="1 0.5 0.5" margin="0.01"
          rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="150"/>
  </default>
  <worldbody>
    <light directional="true" pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" conaffinity="1" condim="3" size="40 40 40" rgba="0.8 0.9 0.8 1"/>
    <body name="torso" pos="0 0 0.75">
      <freejoint name="root"/>
      <geom name="torso" type="sphere" size="0.25"/>
      <body name="front_left_leg" pos="0 0 0">
        <geom name="front_left_aux" type="capsule" size="0.08" fromto="0 0 0  0.2 0.2 0"/>
        <body name="front_left_hip" pos="0.2 0.2 0">
          <joint name="hip_1" type="hinge" axis="0 0 1" pos="0 0 0" range="-30 30"/>
          <geom name="front_left_thigh" type="capsule" size="0.08" fromto="0 0 0  0.2 0.2 0"/>
          <body name="front_left_ankle" pos="0.2 0.2 0">
            <joint name="ankle_1" type="hinge" axis="-1 1 0" pos="0 0 0" range="30 70"/>
            <geom name="front_left_shin" type="capsule" size="0.08" fromto="0 0 0  0.4 0.4 0"/>
          </body>
        </body>
      </body>
      <body name="front_right_leg" pos="0 0 0">
        <geom name="front_right_aux" type="capsule" size="0.08" fromto="0 0 0  -0.2 0.2 0"/>
        <body name="front_right_hip" pos="-0.2 0.2 0">
          <joint name="hip_2" type="hinge" axis="0 0 1" pos="0 0 0" range="-30 30"/>
          <geom name="front_right_thigh" type="capsule" size="0.08" fromto="0 0 0  -0.2 0.2 0"/>
          <body name="front_right_ankle" pos="-0.2 0.2 0">
            <joint name="ankle_2" type="hinge" axis="1 1 0" pos="0 0 0" range="-70 -30"/>
            <geom name="front_right_shin" type="capsule" size="0.08" fromto="0 0 0  -0.4 0.4 0"/>
          </body>
        </body>
      </body>
      <body name="back_left_leg" pos="0 0 0">
        <geom name="back_left_aux" type="capsule" size="0.08" fromto="0 0 0  -0.2 -0.2 0"/>
        <body name="back_left_hip" pos="-0.2 -0.2 0">
          <joint name="hip_3" type="hinge" axis="0 0 1" pos="0 0 0" range="-30 30"/>
          <geom name="back_left_thigh" type="capsule" size="0.08" fromto="0 0 0  -0.2 -0.2 0"/>
          <body name="back_left_ankle" pos="-0.2 -0.2 0">
            <joint name="ankle_3" type="hinge" axis="-1 1 0" pos="0 0 0" range="-70 -30"/>
            <geom name="back_left_shin" type="capsule" size="0.08" fromto="0 0 0  -0.4 -0.4 0"/>
          </body>
        </body>
      </body>
      <body name="back_right_leg" pos="0 0 0">
        <geom name="back_right_aux" type="capsule" size="0.08" fromto="0 0 0  0.2 -0.2 0"/>
        <body name="back_right_hip" pos="0.2 -0.2 0">
          <joint name="hip_4" type="hinge" axis="0 0 1" pos="0 0 0" range="-30 30"/>
          <geom name="back_right_thigh" type="capsule" size="0.08" fromto="0 0 0  0.2 -0.2 0"/>
          <body name="back_right_ankle" pos="0.2 -0.2 0">
            <joint name="ankle_4" type="hinge" axis="1 1 0" pos="0 0 0" range="30 70"/>
            <geom name="back_right_shin" type="capsule" size="0.08" fromto="0 0 0  0.4 -0.4 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hip_4" joint="hip_4"/>
    <motor name="ankle_4" joint="ankle_4"/>
    <motor name="hip_1" joint="hip_1"/>
    <motor name="ankle_1" joint="ankle_1"/>
    <motor name="hip_2" joint="hip_2"/>
    <motor name="ankle_2" joint="ankle_2"/>
    <motor name="hip_3" joint="hip_3"/>
    <motor name="ankle_3" joint="ankle_3"/>
  </actuator>
</mujoco>
