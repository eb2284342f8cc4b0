#!/usr/bin/python3
"""End-to-end test of `seaforce reproduce --quick`: it writes every listed file, every figure is
a drawn image, report.md mentions every figure and table and gives a verdict on every claim,
table4.csv has the paper's six columns, summary.json and manifest.json are consistent with the
files on disk, and the reproduced numbers and verdicts are the ones the quick run gives.

    reproduce_quick_test.py SEAFORCE_EXECUTABLE OUTPUT_DIR
"""

import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys

FIGURES = [
    "fig4_sm.png", "fig5_ism.png", "fig6_ila.png", "fig7_ilar.png", "fig8_ilar.png",
    "fig9_stw.png", "fig10_steps.png", "fig10_normalised.png", "fig10_sm_friction.png",
    "zero_gain.png", "fig11_pid.png", "fig12_pd.png", "fig13_comparison.png",
    "fig14_impact.png", "sweep_psi_kr.png", "margins_eq17.png", "bode_eq25.png",
]
FILES = ["report.md", "summary.json", "manifest.json", "table4.csv", "table4.md"]
TABLE4_COLUMNS = ["high_ila", "high_ilar", "high_adaptive", "low_ila", "low_ilar",
                  "low_adaptive"]
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"

# What `seaforce reproduce --quick` reproduces, measured when this was written (GCC 12, Debian
# 12, the shipped configs): Table 4's per-period RMS and maximum error in 1e-3 Nm, as table4.csv
# prints them. The runs are seeded, but switching laws are not bit-reproducible across compilers
# (docs/reproduction.md), so each number may move by TABLE4_TOLERANCE of itself. A controller
# that does nothing leaves the 200e-3 Nm amplitude's RMS, 141; a doubled integrator step or a
# wrong sign moves these by far more than 5 %.
TABLE4_RMS = [14.14, 8.35, 2.77, 21.94, 13.96, 2.59]
TABLE4_MAX = [23.29, 12.30, 5.97, 33.33, 24.23, 5.25]
TABLE4_TOLERANCE = 0.05
# The verdict on each claim of the quick run, by experiment and statement: 19 yes, 2 partly, 3 no.
VERDICTS = {
    ("fig4", "torque tracking is retained in high and low impedance by every SMC (RMS < 15 % of "
             "the amplitude)"): "yes",
    ("fig9", "ILA and ILAR are chattering-free; STW shows some chattering (less than ISM/SM)"):
        "yes",
    ("fig6", "after the release τ_m changes its amplitude to retain the same tracking (ILA)"):
        "yes",
    ("fig4", "SM behaves similarly to ISM on the sine (RMS within a factor 1.5)"): "yes",
    ("fig8", "ILAR's resonator needs some time to acquire the oscillating energy (Fig. 8)"): "no",
    ("fig10", "SM reaching time about 0.1 s (0.5 Nm) and 0.2 s (1.0 Nm)"): "partly",
    ("fig10", "SM: the reaching time nearly doubles from 0.5 to 1.0 Nm"): "yes",
    ("fig10", "ISM and ILA reaching-phase-free: the same response for both step amplitudes"):
        "yes",
    ("zero_gain", "SM with switching gain 0 is unstable (5 % torque-constant mismatch)"): "yes",
    ("zero_gain", "ISM with switching gain 0 is still stable (same mismatch)"): "yes",
    ("zero_gain", "ERRATA 12: without a loop-gain mismatch SM's zero-gain loop is only marginal "
                  "(pole at 0)"): "yes",
    ("fig11", "passive PID: errors low while held, they increase when the load is released"):
        "yes",
    ("fig12", "passive PD: accurate when free, significant overshoots when held"): "yes",
    ("table4", "ILAR shows an evident improvement w.r.t. ILA (RMS at least 20 % lower)"): "yes",
    ("table4", "the adaptive controller is only slightly better than ILAR (mean RMS of both "
               "conditions lower, by less than a factor 2)"): "partly",
    ("table4", "the passive PID and PD are less accurate than ILA, ILAR and AD (Fig. 13), in both "
               "conditions"): "no",
    ("table4", "ILA and ILAR errors are larger at low impedance than at high (Table 4)"): "yes",
    ("fig14", "the adaptive controller lowers the impact force"): "yes",
    ("fig14", "ILAR keeps higher tracking performance during the impacts"): "no",
    ("sweep", "ILAR improves on ILA for a suitable ψ and k_r (ERRATA 6)"): "yes",
    ("sweep", "the corrected Eq. (25) and its k_r bound predict where ILAR beats ILA in "
              "simulation"): "yes",
    ("margins", "SM's Eq. (14) (k_p = −1) has a small gain margin μ_g = Jm/(Jl + Jh) that "
                "vanishes with the human inertia; ISM's k_p = 0 avoids it"): "yes",
    ("bode", "the resonator reduces the disturbance response near ω_r (Eq. (25)'s notch)"): "yes",
    ("fig12", "passive controllers cannot give the same force dynamics in different "
              "environments"): "yes",
}

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def check_drawn(path, name):
    """A figure is an image of a drawing, not only a file: at least 400 x 200 pixels, and at
    least 3 % of them differ from the background (a blank figure has none; these have 5-51 %)."""
    import matplotlib.image
    import numpy as np
    image = matplotlib.image.imread(path)
    height, width = image.shape[:2]
    ink = float(np.any(np.abs(image[..., :3] - image[0, 0, :3]) > 0.05, axis=-1).mean())
    check(width >= 400 and height >= 200, f"{name}: {width} x {height} pixels")
    check(ink >= 0.03, f"{name}: only {100 * ink:.1f} % of the pixels are drawn")


def main(executable, out):
    if os.path.exists(out):
        shutil.rmtree(out)
    result = subprocess.run([executable, "reproduce", "--quick", "--out", out],
                            capture_output=True, text=True, timeout=600)
    if result.returncode != 0:
        print(result.stdout)
        print(result.stderr, file=sys.stderr)
        print(f"FAIL: seaforce reproduce --quick exited with {result.returncode}")
        return 1
    # One progress line per experiment, with its wall time.
    progress = [l for l in result.stdout.splitlines() if l.startswith("[")]
    check(len(progress) >= 15, f"expected >= 15 progress lines, got {len(progress)}")
    check(all(re.search(r" \d+\.\d\d s  \(\d+ runs?,", l) for l in progress),
          "every progress line gives its experiment's wall time in seconds")
    # The simulations' progress on stderr (a pipe here: plain lines), ending with all of them.
    check(re.search(r"^seaforce: reproduce: (\d+)/\1 runs \(100%\)", result.stderr, re.M),
          "no final progress line on stderr")

    for name in FILES + FIGURES:
        path = os.path.join(out, name)
        check(os.path.isfile(path) and os.path.getsize(path) > 0, f"missing or empty: {name}")
    for name in FIGURES:
        path = os.path.join(out, name)
        if os.path.isfile(path):
            with open(path, "rb") as f:
                check(f.read(8) == PNG_MAGIC, f"{name} is not a PNG")
            check_drawn(path, name)

    with open(os.path.join(out, "report.md"), encoding="utf-8") as f:
        report = f.read()
    for name in FIGURES + ["table4.csv", "table4.md"]:
        check(f"({name})" in report, f"report.md does not link {name}")
    check("**yes**" in report, "report.md has no reproduced claim")
    check("nan" not in report.replace("n/a", ""), "report.md prints a NaN")

    with open(os.path.join(out, "table4.csv"), encoding="utf-8") as f:
        rows = list(csv.reader(f))
    check(rows and rows[0][1:] == TABLE4_COLUMNS,
          f"table4.csv columns {rows[0] if rows else None} != row + {TABLE4_COLUMNS}")
    table = {r[0]: r[1:] for r in rows[1:]}
    for row in ["rms", "sigma_rms", "max", "sigma_max", "periods", "paper_rms", "paper_max"]:
        check(row in table and len(table[row]) == 6, f"table4.csv lacks row {row}")
    if "rms" in table and "max" in table:
        rms = [float(x) for x in table["rms"]]
        mx = [float(x) for x in table["max"]]
        # Physics, not formatting: a per-period maximum is never below the period's RMS, and an
        # error stays far below the 200e-3 Nm amplitude for a working controller.
        check(all(0.0 < r <= m for r, m in zip(rms, mx)), "table4: 0 < RMS <= Max violated")
        for what, got, expected in (("RMS", rms, TABLE4_RMS), ("Max", mx, TABLE4_MAX)):
            for column, g, e in zip(TABLE4_COLUMNS, got, expected):
                check(abs(g - e) <= TABLE4_TOLERANCE * e,
                      f"table4 {what} {column} = {g}, expected {e} +- {100 * TABLE4_TOLERANCE:g} %")
    if "paper_rms" in table:
        check(table["paper_rms"][0] == "13.90", "table4.csv: paper's ILA high RMS is 13.9")

    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    check(summary.get("quick") is True, "summary.json: quick is not true")
    claims = summary.get("claims", [])
    got = {(c["experiment"], c["statement"]): c["verdict"] for c in claims}
    check(len(claims) == len(VERDICTS) == len(got), f"summary.json has {len(claims)} claims")
    for claim, verdict in VERDICTS.items():
        check(got.get(claim) == verdict, f"claim {claim}: verdict {got.get(claim)}, expected {verdict}")
    for claim in set(got) - set(VERDICTS):
        check(False, f"a claim this test does not know: {claim}")
    yes = sum(v == "yes" for v in got.values())
    check(f"claims reproduced: {yes} of {len(claims)}" in result.stdout,
          "the closing line does not give the count of reproduced claims")
    check(all(c["evidence"] for c in claims), "a claim has no evidence")
    for c in claims:
        check(c["statement"] in report, f"report.md lacks the claim: {c['statement']}")
    for key in ["fig4", "fig10", "zero_gain", "table4", "fig14", "sweep", "margins", "bode"]:
        check(key in summary.get("experiments", {}), f"summary.json lacks experiment {key}")
    table4 = summary.get("table4_nm", {})
    check(sorted(table4) == sorted(TABLE4_COLUMNS), "summary.json table4_nm columns")
    # The zero-switching-gain test distinguishes SM from ISM (the paper's observation).
    zero = summary.get("experiments", {}).get("zero_gain", {})
    check(zero.get("zero_gain_sm_mismatch", {}).get("diverged") is True,
          "SM with g = 0 and a 5 % mismatch should diverge")
    check(zero.get("zero_gain_ism_mismatch", {}).get("diverged") is False,
          "ISM with g = 0 should stay bounded")
    t = summary.get("total_wall_seconds")
    check(isinstance(t, (int, float)) and math.isfinite(t) and t > 0, "total_wall_seconds")

    with open(os.path.join(out, "manifest.json"), encoding="utf-8") as f:
        manifest = json.load(f)
    listed = [fig["file"] for fig in manifest["figures"]]
    check(sorted(listed) == sorted(FIGURES), f"manifest figures {listed}")
    for fig in manifest["figures"]:
        for key in ("trace", "traces"):
            names = fig.get(key)
            if names is None:
                continue
            flat = [names] if isinstance(names, str) else [
                n for item in names for n in (item if isinstance(item, list) else [item])]
            for n in flat:
                check(os.path.isfile(os.path.join(out, n)), f"{fig['file']}: missing trace {n}")

    if failures:
        for message in failures:
            print("FAIL:", message)
        return 1
    print(f"ok: {len(FIGURES)} figures, {len(claims)} claims in {out}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
