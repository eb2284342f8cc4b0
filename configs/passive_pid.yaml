# Fig. 11: the passive PID of [36] (P = 10, D = 0.1, I = 4 with a 1 Hz roll-off; ERRATA 7: the
# integral is rolled off as I / (s + 2 pi 1 Hz)) tracking the 4 Hz, 0.2 Nm sine; the frame is
# held, then released at about 3.5 s. The paper: errors are low while held and grow after the
# release.
#
#   seaforce simulate --config configs/passive_pid.yaml
name: passive_pid
description: passive PID on the 4 Hz sine, frame held then released at 3.5 s (Fig. 11)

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

# The hand: a stiff co-contracted grip while held, nothing after the release.
human:
  schedule: hold_release
  stiffness: 10.0                # K while held [Nm/rad] (not in the paper)
  damping: 0.15                  # B while held [Nm s/rad] (not in the paper)
  inertia: 0.0015                # hand inertia while held [kg m^2] (not in the paper)
  released_stiffness: 0.0
  released_damping: 0.0
  released_inertia: 0.0
  release_time: 3.5              # [s]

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
  kind: sine
  amplitude: 0.2                 # [Nm]
  frequency: 4.0                 # [Hz]

controller:
  kind: pid
  p_gain: 10.0                   # P [-]
  i_gain: 4.0                    # I [1/s]
  d_gain: 0.1                    # D [s]
  integral_rolloff: 1.0          # [Hz] (ERRATA 7)
  feedforward_gain: 1.0          # tau_m += tau_d

sim:
  duration: 5.5                  # [s]
  control_rate: 3000.0           # [Hz], the prototype's loop
  seed: 1
