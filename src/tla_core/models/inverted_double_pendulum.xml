<!-- InvertedDoublePendulum: a cart with two hinged poles and a tip site (written for this project
     from the published specification: RK4 at 0.01 s, joint damping 0.05, poles 0.6 long,
     motor gear 500 with ctrl in [-1, 1]). -->
<mujoco model="inverted_double_pendulum">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.01" integrator="RK4" gravity="0 0 -9.81"/>
  <default>
    <joint damping="0.05"/>
    <geom contype="0" conaffinity="0" friction="1 0.1 0.1"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" pos="0 0 -3" size="0 0 1" rgba="0.8 0.9 0.8 1"/>
    <geom name="rail" type="capsule" size="0.02" fromto="-1 0 0  1 0 0" rgba="0.3 0.3 0.7 1"/>
    <body name="cart" pos="0 0 0">
      <joint name="slider" type="slide" axis="1 0 0" pos="0 0 0" limited="true" range="-1 1"/>
      <geom name="cart" type="capsule" size="0.1" fromto="-0.1 0 0  0.1 0 0" rgba="0.7 0.7 0 1"/>
      <body name="pole" pos="0 0 0">
        <joint name="hinge" type="hinge" axis="0 1 0" pos="0 0 0"/>
        <geom name="pole" type="capsule" size="0.045" fromto="0 0 0  0 0 0.6" rgba="0 0.7 0.7 1"/>
        <body name="pole2" pos="0 0 0.6">
          <joint name="hinge2" type="hinge" axis="0 1 0" pos="0 0 0"/>
          <geom name="pole2" type="capsule" size="0.045" fromto="0 0 0  0 0 0.6" rgba="0 0.7 0.7 1"/>
          <site name="tip" pos="0 0 0.6" size="0.01"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="slide" joint="slider" gear="500" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
