#!/usr/bin/python3
"""Example 05: a Monte Carlo sweep on a dask cluster. ILA and ILAR, each on 40 plants whose spring
stiffness and motor inertia differ from the controller's nominal model (uniform, +-10 %), at two
human stiffnesses; the runs go to the cluster's workers in chunks, and the numbers are those
`seaforce sweep` writes for the same options, whichever machines ran them.

    PYTHONPATH=build/python /usr/bin/python3 examples/05_distributed_sweep.py
    PYTHONPATH=build/python /usr/bin/python3 examples/05_distributed_sweep.py tcp://host:8786

With an address, the same code runs on that scheduler's workers (`dask scheduler` on one machine,
`dask worker tcp://host:8786` on each of the others, every one with seaforce importable); without
one it starts a small cluster in this process.
"""

import os
import sys

import seaforce
from distributed import Client

CONFIGS = os.environ.get("SEAFORCE_CONFIG_DIR",
                         os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "configs"))


def run(client):
    return seaforce.sweep(
        os.path.join(CONFIGS, "sine_hold_release.yaml"), controllers=["ila", "ilar"],
        grid={"human.stiffness": "50:500:2"}, monte_carlo=40,
        perturb={"plant.spring_stiffness": "10%", "plant.motor_inertia": "10%"}, seed=1,
        overrides={"sim.duration": 1.5, "human.release_time": 0.75}, client=client)


def main():
    if len(sys.argv) > 1:
        with Client(sys.argv[1]) as client:
            result = run(client)
    else:
        with Client(n_workers=1, threads_per_worker=2, processes=False,
                    dashboard_address=None) as client:
            result = run(client)
    print(f"{result.rows} runs; whole_run.rms [1e-3 Nm] over the samples that did not diverge:")
    print(f"{'law':<5}{'K_h':>6}{'mean':>8}{'std':>8}{'worst':>8}{'diverged':>10}")
    for group in result.statistics:
        s = group["metrics"]["whole_run.rms"]
        print(f"{group['controller']:<5}{group['parameters']['human.stiffness']:>6g}"
              f"{1e3 * s['mean']:8.3f}{1e3 * s['std']:8.3f}{1e3 * s['worst']:8.3f}"
              f"{group['diverged']:>10}")


if __name__ == "__main__":
    main()
