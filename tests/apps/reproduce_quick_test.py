#!/usr/bin/python3
"""End-to-end test of `seaforce reproduce --quick`: it writes every listed file, report.md
mentions every figure and table and gives a verdict on every claim, table4.csv has the paper's six
columns, summary.json and manifest.json are consistent with the files on disk.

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

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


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
        check(all(r < 200.0 for r in rms), f"table4 RMS not below the amplitude: {rms}")
    if "paper_rms" in table:
        check(table["paper_rms"][0] == "13.90", "table4.csv: paper's ILA high RMS is 13.9")

    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    check(summary.get("quick") is True, "summary.json: quick is not true")
    claims = summary.get("claims", [])
    check(len(claims) >= 20, f"summary.json has {len(claims)} claims")
    check(all(c["verdict"] in ("yes", "partly", "no") for c in claims), "bad verdict")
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
