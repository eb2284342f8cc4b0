# The calibration of docs/reproduction.md ("Calibrated model"): the model parameters the paper
# leaves open, fitted to half of the numbers it reports, and the other half predicted.
#
#   seaforce calibrate --spec configs/calibration/paper.yaml --out out/calibrate
#
# Split. fit: Table 4's six RMS entries (ILA, ILAR, AD at high and low impedance). predict:
# Table 4's six Max entries and Fig. 10's two SM reaching times (about 0.1 s and 0.2 s), which
# the search never evaluates. Table 4's sigma rows are left out: the simulated hand is
# deterministic, so its per-period spread is near zero whatever these parameters are.
#
# Parameters: the motor's Coulomb friction and the link-acceleration filter (the two the configs
# chose by hand to match ILA's two RMS entries, docs/reproduction.md), and the held hand's
# impedance K, B, J (the simulator's defaults for a stiff grip; the paper gives none). Each run
# is the shipped scenario file, then these values, then the target's `set`, as reproduce runs it.
configs: ..
optimizer: bobyqa
# Two starts, the shipped values and one drawn point: the acceleration filter's effect on the
# free error is not monotone (it has a minimum near 24 Hz), so one local search can stop in the
# wrong valley.
budget: 120
starts: 2
seed: 1

parameters:
  - {path: plant.motor_friction, lower: 0.0, upper: 0.4}              # [Nm]
  - {path: sensors.acceleration_cutoff, lower: 5.0, upper: 100.0, log: true}  # [Hz]
  - {path: human.stiffness, lower: 1.0, upper: 100.0, log: true}      # K held [Nm/rad]
  - {path: human.damping, lower: 0.01, upper: 1.5, log: true}         # B held [Nm s/rad]
  - {path: human.inertia, lower: 2.0e-4, upper: 0.01, log: true}      # J held [kg m^2]

# Table 4 [Nm]: 120 whole 4 Hz periods after 1 s (12 with --quick), as reproduce's Table 4;
# the adaptive controller's error against its reference model (Appendix B).
targets:
  - {id: high_ila_rms, source: "Table 4, high impedance, ILA, RMS", config: sine_held.yaml,
     set: [controller.kind=ila], metric: rms_mean, periods: 120, paper: 13.9e-3, role: fit}
  - {id: high_ilar_rms, source: "Table 4, high impedance, ILAR, RMS", config: sine_held.yaml,
     set: [controller.kind=ilar], metric: rms_mean, periods: 120, paper: 5.3e-3, role: fit}
  - {id: high_ad_rms, source: "Table 4, high impedance, AD, RMS", config: sine_held.yaml,
     set: [controller.kind=adaptive], metric: rms_mean, periods: 120, paper: 6.0e-3, role: fit}
  - {id: low_ila_rms, source: "Table 4, low impedance, ILA, RMS", config: sine_free.yaml,
     set: [controller.kind=ila], metric: rms_mean, periods: 120, paper: 21.0e-3, role: fit}
  - {id: low_ilar_rms, source: "Table 4, low impedance, ILAR, RMS", config: sine_free.yaml,
     set: [controller.kind=ilar], metric: rms_mean, periods: 120, paper: 9.5e-3, role: fit}
  - {id: low_ad_rms, source: "Table 4, low impedance, AD, RMS", config: sine_free.yaml,
     set: [controller.kind=adaptive], metric: rms_mean, periods: 120, paper: 6.2e-3, role: fit}

  - {id: high_ila_max, source: "Table 4, high impedance, ILA, Max", config: sine_held.yaml,
     set: [controller.kind=ila], metric: max_mean, periods: 120, paper: 22.4e-3, role: predict}
  - {id: high_ilar_max, source: "Table 4, high impedance, ILAR, Max", config: sine_held.yaml,
     set: [controller.kind=ilar], metric: max_mean, periods: 120, paper: 10.8e-3, role: predict}
  - {id: high_ad_max, source: "Table 4, high impedance, AD, Max", config: sine_held.yaml,
     set: [controller.kind=adaptive], metric: max_mean, periods: 120, paper: 13.6e-3,
     role: predict}
  - {id: low_ila_max, source: "Table 4, low impedance, ILA, Max", config: sine_free.yaml,
     set: [controller.kind=ila], metric: max_mean, periods: 120, paper: 32.0e-3, role: predict}
  - {id: low_ilar_max, source: "Table 4, low impedance, ILAR, Max", config: sine_free.yaml,
     set: [controller.kind=ilar], metric: max_mean, periods: 120, paper: 18.6e-3, role: predict}
  - {id: low_ad_max, source: "Table 4, low impedance, AD, Max", config: sine_free.yaml,
     set: [controller.kind=adaptive], metric: max_mean, periods: 120, paper: 13.5e-3,
     role: predict}

  # Fig. 10's caption [s]: SM's surface reaching time on the held frame, as reproduce measures it.
  - {id: sm_reaching_0.5, source: "Fig. 10, SM, step of 0.5 Nm", config: step.yaml,
     set: [controller.kind=sm, reference.amplitude=0.5], metric: surface_reaching_time,
     paper: 0.1, role: predict}
  - {id: sm_reaching_1.0, source: "Fig. 10, SM, step of 1.0 Nm", config: step.yaml,
     set: [controller.kind=sm, reference.amplitude=1.0], metric: surface_reaching_time,
     paper: 0.2, role: predict}
