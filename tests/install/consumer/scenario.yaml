# The consumer's scenario: ILA tracking the 4 Hz, 0.2 Nm sine with the wood frame held, the
# prototype's sensors, 0.5 s. Every field not given keeps its default.
name: install_consumer
description: ILA on a held frame, 4 Hz 0.2 Nm sine, 0.5 s

human:
  schedule: held

reference:
  kind: sine
  amplitude: 0.2                 # [Nm]
  frequency: 4.0                 # [Hz]

controller:
  kind: ila

sim:
  duration: 0.5                  # [s]
  control_rate: 3000.0           # [Hz]
