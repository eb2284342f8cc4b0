# Table 4 and Fig. 13, low impedance: 4 Hz, 0.2 Nm sinusoidal torque tracking with the wood frame
# free (never held), a separate test as in the paper. `seaforce reproduce` runs it with
# controller.kind = ila, ilar, adaptive, pid and pd; per-period statistics over 120 whole periods
# after a 1 s settling time (sim.duration = 31 s; --quick uses fewer periods).
#
#   seaforce simulate --config configs/sine_free.yaml --controller adaptive
name: sine_free
description: 4 Hz 0.2 Nm sine, wood frame free for the whole run (Table 4, low impedance)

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

# The hand: a stiff co-contracted grip while held (unused: the frame is never held).
human:
  schedule: free
  stiffness: 10.0                # K while held [Nm/rad] (not in the paper)
  damping: 0.15                  # B while held [Nm s/rad] (not in the paper)
  inertia: 0.0015                # hand inertia while held [kg m^2] (not in the paper)
  released_stiffness: 0.0
  released_damping: 0.0
  released_inertia: 0.0
  release_time: 1.4              # [s], unused by `free`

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

# Section 5 gains with ERRATA 2: lambda1 = 2 sqrt(k/Jm), lambda2 = k/Jm (8 Hz, k_p = 0).
controller:
  kind: ila
  lambda1: auto
  lambda2: auto
  switching_gain: 0.5            # Table 2's k [Nm]
  boundary_layer: 20.0           # Phi [Nm/s]
  reset_threshold: 30.0          # w_th [Nm/s]
  # ILA has no resonator: `--controller ilar` adds it with its preset (4 Hz, psi = 0.9,
  # k_r = 0.2) and keeps the values above; set controller.resonator.* after the kind.

sim:
  duration: 31.0                  # [s]
  control_rate: 3000.0           # [Hz], the prototype's loop
  seed: 1
