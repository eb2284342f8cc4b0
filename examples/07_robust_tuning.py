#!/usr/bin/python3
"""Example 07: robust tuning. The boundary layer Phi and the switching gain g of ILA, tuned for the
mean whole-run RMS error over 6 Monte Carlo hands and motors (hand stiffness and inertia +-50 %,
torque constant +-5 %) under a chattering budget every sample must keep, then judged on 6
held-out samples the search never saw. The same search runs here and with its candidates on a
dask cluster, and gives the same numbers.

    PYTHONPATH=build/python /usr/bin/python3 examples/07_robust_tuning.py
    PYTHONPATH=build/python /usr/bin/python3 examples/07_robust_tuning.py tcp://host:8786

With an address the candidates go to that scheduler's workers; without one a small cluster is
started in this process.
"""

import os
import sys

import numpy as np
import seaforce
from distributed import Client

CONFIGS = os.environ.get("SEAFORCE_CONFIG_DIR",
                         os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs"))
CONFIG = os.path.join(CONFIGS, "sine_hold_release.yaml")
SHORT = {"sim.duration": 1.5, "human.release_time": 0.75}
OPTIONS = dict(
    params={"controller.boundary_layer": (5, 40), "controller.switching_gain": (0.2, 1.0)},
    monte_carlo=6,
    perturb={"human.stiffness": "50%", "human.inertia": "50%", "plant.torque_constant": "5%"},
    seed=1, limits=["chattering.rms_above_cutoff<=0.006"], budget=24, overrides=SHORT)


def main():
    local = seaforce.tune(CONFIG, "ila", **OPTIONS)
    if len(sys.argv) > 1:
        with Client(sys.argv[1]) as client:
            remote = seaforce.tune(CONFIG, "ila", client=client, **OPTIONS)
    else:
        with Client(n_workers=1, threads_per_worker=2, processes=False,
                    dashboard_address=None) as client:
            remote = seaforce.tune(CONFIG, "ila", client=client, **OPTIONS)

    r = local
    print(f"{r.evaluations} candidates (CMA-ES, {r.population} x {r.generations + 1} "
          f"generations), {int(r.feasible.sum())} within the chattering budget")
    for key in r.parameters:
        print(f"  {key}: start {r.start[key]:.4g}, tuned {r.tuned[key]:.4g}")
    print(f"whole_run.rms mean [1e-3 Nm]   training (seed {r.seed})   held-out (seed "
          f"{r.held_out_seed})")
    print(f"  start {1e3 * r.objective[0]:26.3f} {1e3 * r.held_out_start.objective:20.3f}")
    print(f"  tuned {1e3 * r.objective[r.best]:26.3f} {1e3 * r.held_out_tuned.objective:20.3f}")
    change = r.held_out_tuned.objective / r.held_out_start.objective - 1
    print(f"  held-out change: {100 * change:+.1f} %")

    same = (np.array_equal(remote.values, local.values)
            and np.array_equal(remote.objective, local.objective)
            and remote.held_out_tuned.objective == local.held_out_tuned.objective)
    print(f"on the dask cluster: the same {remote.evaluations} candidates and objectives: "
          f"{'yes' if same else 'NO'}")

    # The tuned scenario is a whole scenario: simulate it on the nominal hand and motor.
    start = r.scenario.copy()
    start.update(r.start)
    for name, s in (("start", start), ("tuned", r.scenario)):
        m = seaforce.simulate(s).metrics
        print(f"  nominal run, {name}: RMS error {1e3 * m.error.rms:.3f} 1e-3 Nm, chattering "
              f"{1e3 * m.chattering.rms_above_cutoff:.3f} 1e-3 Nm")
    if not same:
        sys.exit(1)


if __name__ == "__main__":
    main()
