<!--
  Test model: the Table 1 SEA in relative coordinates. The link hangs on the rotor through the
  hinge "deflection" (its angle is theta_h - theta_m, its joint stiffness the spring), the rotor
  carries part of its inertia as armature, the link's inertia frame is turned about the hinge,
  and the human body sits off-axis: everything the engine must map to Eq. (8) exactly. The
  vertical axis keeps gravity out.
-->
<mujoco model="seaforce_test_sea_relative">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="8.3333333333333e-05" integrator="RK4"/>
  <worldbody>
    <body name="rotor">
      <joint name="rotor" type="hinge" axis="0 0 -1" armature="0.0001" damping="0.01"/>
      <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
      <body name="arm" pos="0 0 0.05">
        <joint name="deflection" type="hinge" axis="0 0 -1" stiffness="3" damping="0.5"/>
        <inertial pos="0.03 0.01 0" mass="0.05" quat="0.9238795 0 0 0.3826834"
                  diaginertia="6e-5 7e-5 1e-4"/>
        <geom type="box" size="0.04 0.005 0.005" pos="0.04 0 0"/>
        <body name="grip" pos="0.06 0.02 0">
          <inertial pos="0 0 0" mass="1e-3" diaginertia="1e-7 1e-7 1e-7"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
