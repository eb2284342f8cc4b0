<!--
  Test model: the Table 1 SEA with the bodies MuJoCo calls "simple" (a lone hinge through the
  centre of mass, no children), whose mass matrix MuJoCo would otherwise copy from constants
  computed at compile time. The link body itself carries the human inertia.
-->
<mujoco model="seaforce_test_sea_simple">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="8.3333333333333e-05" integrator="RK4"/>
  <worldbody>
    <body name="rotor">
      <joint name="motor" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.3" diaginertia="0.0003 0.0003 0.0003"/>
    </body>
    <body name="frame" pos="0 0 0.05">
      <joint name="link" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
    </body>
  </worldbody>
  <tendon>
    <fixed name="spring" stiffness="1">
      <joint joint="motor" coef="1"/>
      <joint joint="link" coef="-1"/>
    </fixed>
  </tendon>
</mujoco>
