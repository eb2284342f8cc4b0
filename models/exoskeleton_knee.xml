<!--
  seaforce: an example of plugging one's own MJCF into the MuJoCo engine (docs/mujoco.md): the
  knee joint of a lower-limb exoskeleton on a test stand, driven by a geared motor through a
  torsional spring, with the wearer's shank strapped to the link.

  Unlike sea_wood.xml it uses relative coordinates: the shank hangs on the rotor's output
  through the hinge "knee_spring", whose angle is the spring's deflection theta_h - theta_m and
  whose joint stiffness is the spring (tau_s = k (theta_m - theta_h) exactly, since the joint
  spring acts on that angle). The names differ from the shipped models, so a scenario names them:

    sim:
      engine: mujoco
      mujoco_model: exoskeleton_knee.xml
      mujoco_motor_joint: knee_motor
      mujoco_link_joint: knee_spring
      mujoco_spring: knee_spring
      mujoco_human_body: shank_cuff
      mujoco_obstacle_geom: ""            # no obstacle in this model
      mujoco_use_model_parameters: true   # this file's numbers are the truth

  Numbers (effective, as MujocoPlantEngine::effective_parameters() reports them):
    Jm = gearbox output body 0.001 + reflected rotor (armature, 30^2 x 1.1e-5) 0.0099
       = 0.0109 kg m^2; gearbox friction 0.3 Nm, viscous 0.02 Nm s/rad
    k  = 100 Nm/rad
    Jl = shank 0.045 + 3.2 kg x 0.24^2 m^2 = 0.22932 kg m^2 (about the knee axis)
  Dry friction: MuJoCo's frictionloss is a soft constraint. With its default solreffriction
  (0.02 s) and solimpfriction (0.9 ...), a rotor held by less than the friction still creeps,
  and this model's response then differs from an ideal Coulomb friction (seaforce's builtin
  plant) by 7-17 % of the spring torque; with the values on "knee_motor" (a time constant of two
  steps, the smallest MuJoCo accepts, and an impedance of 0.99, the values the engine writes
  when it applies a plant section) the difference is 0.1 %.
  The knee axis is horizontal, so gravity loads the shank (3.2 x 9.81 x 0.24 = 7.53 Nm/rad of
  pendulum stiffness about the hanging pose); seaforce's builtin plant has no gravity, which is
  one reason to use MuJoCo for such a model.
-->
<mujoco model="seaforce_exoskeleton_knee">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="8.3333333333333e-05" integrator="Euler" gravity="0 0 -9.81"/>

  <default>
    <geom contype="0" conaffinity="0" density="0"/>
  </default>

  <worldbody>
    <body name="thigh" pos="0 0 0.9">
      <geom name="thigh_cuff" type="capsule" fromto="0 0 0 0 0 0.35" size="0.06"
            rgba="0.85 0.7 0.6 0.5"/>
      <geom name="stand" type="box" size="0.03 0.12 0.05" pos="-0.08 0 0.2" rgba="0.3 0.3 0.3 1"/>

      <body name="gearbox_output" pos="0 0.09 0">
        <!-- solreffriction / solimpfriction: stiff dry friction (see the note above). -->
        <joint name="knee_motor" type="hinge" axis="0 1 0" armature="0.0099" damping="0.02"
               frictionloss="0.3" solreffriction="1.6666666666667e-04 1"
               solimpfriction="0.99 0.99 0.001 0.5 2"/>
        <inertial pos="0 0 0" mass="0.6" diaginertia="0.001 0.001 0.001"/>
        <geom name="motor_housing" type="cylinder" size="0.045 0.03" euler="1.5707963 0 0"
              rgba="0.2 0.2 0.6 1"/>

        <body name="shank" pos="0 0 0">
          <joint name="knee_spring" type="hinge" axis="0 1 0" stiffness="100" damping="0"/>
          <inertial pos="0 -0.09 -0.24" mass="3.2" diaginertia="0.045 0.045 0.004"/>
          <geom name="shank_frame" type="box" size="0.012 0.008 0.22" pos="0 0 -0.22"
                rgba="0.7 0.7 0.75 1"/>
          <body name="shank_cuff" pos="0 -0.09 -0.24">
            <inertial pos="0 0 0" mass="1e-6" diaginertia="1e-12 1e-12 1e-12"/>
            <geom name="shank_leg" type="capsule" fromto="0 0 0.2 0 0 -0.18" size="0.05"
                  rgba="0.85 0.7 0.6 0.5"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
