# Fig. 10: torque steps in the high impedance condition (the frame held for the whole run).
# `seaforce reproduce` runs it with controller.kind = sm, ism, ila and reference.amplitude = 0.5
# and 1.0 Nm, and measures the reaching time (the paper: SM about 0.1 s and 0.2 s; ISM and ILA
# respond with the same shape to both amplitudes; ERRATA 12: the ideal SM reaching time is
# lambda A Jm / (g k), friction lengthens it).
#
#   seaforce simulate --config configs/step.yaml --controller sm --set reference.amplitude=1.0
name: step
description: torque step of 0.5 Nm at 0.05 s, frame held (Fig. 10)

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

# The hand: a stiff co-contracted grip while held; the schedule keeps it held.
human:
  schedule: held
  stiffness: 10.0                # K while held [Nm/rad] (not in the paper)
  damping: 0.15                  # B while held [Nm s/rad] (not in the paper)
  inertia: 0.0015                # hand inertia while held [kg m^2] (not in the paper)
  released_stiffness: 0.0
  released_damping: 0.0
  released_inertia: 0.0
  release_time: 1.4              # [s], unused by `held`

contact:
  enabled: false

# The prototype's measurement chain (ERRATA 11): 0.018 deg encoders, pulse-timing velocities,
# a filtered finite-difference link acceleration, one period of actuation delay at 3 kHz.
sensors:
  encoder_resolution_deg: 0.018
  velocity_estimator: pulse_timing
  acceleration_cutoff: 15.0      # [Hz] (not in the paper; see docs/reproduction.md)
  actuation_delay_samples: 1

reference:
  kind: step
  amplitude: 0.5                 # [Nm]; 1.0 for the right column of Fig. 10
  start_time: 0.05               # [s]

# Section 5 gains with ERRATA 2: lambda1 = 2 sqrt(k/Jm) (8 Hz). SM has no lambda2, boundary
# layer or reset: `--controller ism|ila|ilar` takes those from the kind's preset.
controller:
  kind: sm
  lambda1: auto
  switching_gain: 0.5            # Table 2's k [Nm]

sim:
  duration: 0.6                  # [s]
  control_rate: 3000.0           # [Hz], the prototype's loop
  seed: 1
