# Fig. 14: the intermittent impact test. The free wood frame swings while the actuator tracks
# the 4 Hz, 0.2 Nm sine, and hits a semi-rigid body (a unilateral spring-damper) once per period.
# `seaforce reproduce` runs it with controller.kind = adaptive (top of Fig. 14) and ilar
# (bottom) and reports the peak contact torques. The paper: the adaptive controller lowers its
# gains and the impact force; ILAR keeps tracking with higher impact forces.
#
#   seaforce simulate --config configs/impact.yaml --controller ilar
name: impact
description: 4 Hz 0.2 Nm sine, free frame hitting a semi-rigid body each period (Fig. 14)

# The true actuator: Table 1, with the wood frame as the link. Friction is not in the paper
# (ERRATA 12); the values are the ones chosen in docs/reproduction.md.
plant:
  spring_stiffness: 1.040        # k [Nm/rad]
  torque_constant: 0.42          # kt [Nm/A]
  motor_inertia: 0.00041         # Jm [kg m^2]
  link_inertia: 0.00025          # J_W, the wood frame [kg m^2]
  motor_friction: 0.05           # Coulomb [Nm] (not in the paper; see docs/reproduction.md)
  motor_viscous_friction: 2.0e-4 # [Nm s/rad] (not in the paper)
  link_viscous_friction: 1.0e-3  # [Nm s/rad] (not in the paper)

# The hand: a stiff co-contracted grip while held; never held here.
human:
  schedule: free
  stiffness: 10.0                # K while held [Nm/rad] (not in the paper)
  damping: 0.15                  # B while held [Nm s/rad] (not in the paper)
  inertia: 0.0015                # hand inertia while held [kg m^2] (not in the paper)
  # A light spring-damper (the arm support's cabling) keeps the free frame swinging about its
  # rest angle: without it a sine torque from rest drifts the frame away from the body.
  released_stiffness: 0.05       # [Nm/rad] (not in the paper)
  released_damping: 0.002        # [Nm s/rad] (not in the paper)
  released_inertia: 0.0
  release_time: 1.4              # [s], unused by `free`

# The semi-rigid body: the frame's free swing is about +-1.3 rad at 4 Hz; the body stops it
# on the positive side.
contact:
  enabled: true
  position: 0.8                  # [rad]
  side: 1.0
  stiffness: 30.0                # [Nm/rad]
  damping: 0.02                  # [Nm s/rad]

# The prototype's measurement chain (ERRATA 11): 0.018 deg encoders, pulse-timing velocities,
# a filtered finite-difference link acceleration, one period of actuation delay at 3 kHz.
sensors:
  encoder_resolution_deg: 0.018
  velocity_estimator: pulse_timing
  acceleration_cutoff: 15.0      # [Hz] (not in the paper; see docs/reproduction.md)
  actuation_delay_samples: 1

reference:
  kind: sine
  amplitude: 0.2                 # [Nm]
  frequency: 4.0                 # [Hz]

# Appendix B with the preset of `controller.kind: adaptive` (docs/configuration.md lists its
# fields); reproduce also runs this file with `controller.kind=ilar`, ILAR's preset.
controller:
  kind: adaptive

sim:
  duration: 4.0                  # [s]
  control_rate: 3000.0           # [Hz], the prototype's loop
  seed: 1
