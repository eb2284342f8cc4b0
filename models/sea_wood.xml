<!--
  seaforce: the SEA test bench of Calanca, Capisani, Fiorini (Fig. 3, Table 1) with the
  lightweight wood frame as the arm support.

  Coordinates. Two coaxial hinges on the world, "motor" (theta_m) and "link" (theta_h), coupled by
  the fixed tendon "spring" whose length is theta_m - theta_h. Its passive force
  -k (L - springlength) enters the two dofs through the tendon Jacobian (+1, -1), so the spring
  torque is exactly tau_s = k (theta_m - theta_h) and the mass matrix is diag(Jm, Jl): Eq. (8)
  with no approximation. (models/exoskeleton_knee.xml shows the other choice: a relative hinge.)

  Parameters. The values below are Table 1 and seaforce's defaults (include/seaforce/model/
  sea_parameters.hpp); seaforce's MuJoCo engine overwrites them from the scenario's plant section
  when it loads this file, so that both engines always simulate the same plant.
    rotor   Izz = Jm = 0.00041 kg m^2, viscous friction 2e-4 Nm s/rad, Coulomb friction 0.1 Nm
    link    Izz_com + m d^2 = 0.000125 + 0.05 * 0.05^2 = 0.00025 kg m^2 = J_W, bearing 1e-3 Nm s/rad
    spring  k = 1.040 Nm/rad
  The hinge axis is vertical, so gravity exerts no torque, as on the horizontal bench.

  Human. "hand" is welded to the link: seaforce writes the human inertia J(t) into its Izz each
  step (the parallel-axis term of its negligible mass stays constant, so Izz adds exactly J about
  the hinge) and applies the impedance and active torques of the shared human model as a
  generalised force on the link.

  Obstacle. The semi-rigid body of the impact test: the sphere "pad" at 0.1 m on the arm meets
  the box "obstacle" at theta_h = 0.3 rad (contact.position). The engine rotates the obstacle
  about the hinge axis to match the scenario's contact.position and sets its solref/solimp from
  contact.stiffness/damping (docs/mujoco.md); with contact disabled the obstacle does not collide.
-->
<mujoco model="seaforce_sea_wood">
  <compiler angle="radian" fusestatic="false" inertiafromgeom="false"/>
  <!-- RK4, like the builtin plant: at the 83 us sub-step, semi-implicit Euler's half-step phase
       lag is enough to change the chattering of the switching controllers (ISM's per-period
       RMS error is 18-19 % lower than with RK4, which agrees with the builtin RK4 and with
       both engines at 64 sub-steps; docs/mujoco.md). The engine sets timestep to the scenario's sub-step. -->
  <option timestep="8.3333333333333e-05" integrator="RK4" gravity="0 0 -9.81"/>

  <default>
    <geom contype="0" conaffinity="0" condim="1" density="0"/>
  </default>

  <worldbody>
    <geom name="base" type="cylinder" size="0.045 0.01" pos="0 0 -0.035" rgba="0.3 0.3 0.3 1"/>

    <body name="rotor" pos="0 0 0">
      <joint name="motor" type="hinge" axis="0 0 1" damping="2e-4" frictionloss="0.1"/>
      <inertial pos="0 0 0" mass="0.35" diaginertia="0.00025 0.00025 0.00041"/>
      <geom name="rotor" type="cylinder" size="0.03 0.02" rgba="0.2 0.2 0.7 1"/>
      <geom name="rotor_mark" type="box" size="0.028 0.003 0.021" pos="0.0 0 0"
            rgba="0.9 0.9 0.9 1"/>
    </body>

    <body name="link" pos="0 0 0.06">
      <joint name="link" type="hinge" axis="0 0 1" damping="1e-3"/>
      <inertial pos="0.05 0 0" mass="0.05" diaginertia="1.0e-5 1.25e-4 1.25e-4"/>
      <geom name="hub" type="cylinder" size="0.015 0.012" rgba="0.6 0.45 0.25 1"/>
      <geom name="frame" type="box" size="0.05 0.008 0.006" pos="0.05 0 0"
            rgba="0.6 0.45 0.25 1"/>
      <geom name="pad" type="sphere" size="0.01" pos="0.1 0 0" conaffinity="2"
            rgba="0.2 0.2 0.2 1"/>
      <body name="hand" pos="0.08 0 0">
        <inertial pos="0 0 0" mass="1e-6" diaginertia="1e-12 1e-12 1e-12"/>
        <geom name="hand" type="ellipsoid" size="0.02 0.045 0.012" pos="0 0 0.02"
              rgba="0.9 0.75 0.65 0.6"/>
      </body>
    </body>

    <!-- The face y' = 0 of the box, in a frame turned by 0.3 + asin(0.01 / 0.1) about z, is
         tangent to the pad when theta_h = 0.3 rad. -->
    <body name="obstacle" pos="0 0 0" euler="0 0 0.40016742116155982">
      <geom name="obstacle" type="box" size="0.015 0.01 0.015" pos="0.1 0.01 0.06"
            contype="2" priority="1" solref="-30000 -20" solimp="0.005 0.005 0.001 0.5 2"
            rgba="0.7 0.2 0.2 1"/>
    </body>
  </worldbody>

  <tendon>
    <fixed name="spring" stiffness="1.040" damping="0" springlength="0">
      <joint joint="motor" coef="1"/>
      <joint joint="link" coef="-1"/>
    </fixed>
  </tendon>
</mujoco>
