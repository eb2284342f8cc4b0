# Section 5.1's zero-switching-gain test: "if we set the gain k = 0, the SM algorithm is unstable,
# while the ISM algorithm is still stable". With k = 0 only the equivalent controls act: Eq. (14)
# (k_p = -1) leaves a closed-loop pole at s = 0, so SM can only diverge when the torque-loop gain
# exceeds one (ERRATA 12). This scenario makes the plant's torque constant 5 % larger than the
# controller's nominal 0.42 Nm/A. `seaforce reproduce` runs SM and ISM on it, and on the same
# scenario with plant.torque_constant = 0.42 (no mismatch) for contrast.
#
#   seaforce simulate --config configs/zero_gain_mismatch.yaml --controller sm
name: zero_gain_mismatch
description: sine held, switching gain 0, plant torque constant 5 % above nominal (SM vs ISM)

# The true actuator: Table 1, with the wood frame as the link. Friction is not in the paper
# (ERRATA 12); the values are the ones chosen in docs/reproduction.md.
plant:
  spring_stiffness: 1.040        # k [Nm/rad]
  torque_constant: 0.441          # 5 % above the nominal 0.42 [Nm/A]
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
  kind: sine
  amplitude: 0.2                 # [Nm]
  frequency: 4.0                 # [Hz]

# Section 5 gains with ERRATA 2: lambda1 = 2 sqrt(k/Jm) (8 Hz). SM has no lambda2, boundary
# layer or reset: `--controller ism|ila|ilar` takes those from the kind's preset.
controller:
  kind: sm
  lambda1: auto
  switching_gain: 0.0            # Table 2's k [Nm]: zero, only the equivalent control acts
  nominal:
    torque_constant: 0.42        # what the controller believes [Nm/A]

sim:
  duration: 6.0                  # [s]
  control_rate: 3000.0           # [Hz], the prototype's loop
  seed: 1
