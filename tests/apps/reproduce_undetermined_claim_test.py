#!/usr/bin/python3
"""`seaforce reproduce` must not pass off a claim whose numbers are NaN as a verdict: with Fig. 10's
step runs cut short, SM never reaches its sliding surface, so the reaching times are NaN. Every
trace is finite, yet the claims about the reaching time get the verdict "undetermined" (not "no",
which a comparison with NaN would give), the report says so, summary.json keeps null for the
missing times, and the command exits 4 naming the claim.

    reproduce_undetermined_claim_test.py SEAFORCE_EXECUTABLE CONFIGS_DIR WORK_DIR
"""

import json
import os
import re
import shutil
import subprocess
import sys

EXIT_NON_FINITE = 4  # apps/seaforce/exit_codes.hpp
CLAIM = "SM reaching time about 0.1 s (0.5 Nm) and 0.2 s (1.0 Nm)"


def main(executable, configs, work):
    if os.path.exists(work):
        shutil.rmtree(work)
    shutil.copytree(configs, os.path.join(work, "configs"))
    step = os.path.join(work, "configs", "step.yaml")
    with open(step, encoding="utf-8") as f:
        text = f.read()
    # The step comes at 0.05 s and SM needs about 0.045 s to reach w = 0: stop at 0.06 s.
    text, count = re.subn(r"(\n  duration:) 0\.6 ", r"\1 0.06", text)
    if count != 1:
        print("FAIL: configs/step.yaml has no `sim.duration: 0.6` to shorten")
        return 1
    with open(step, "w", encoding="utf-8") as f:
        f.write(text)

    out = os.path.join(work, "out")
    result = subprocess.run(
        [executable, "reproduce", "--quick", "--no-plots", "--quiet", "--configs",
         os.path.join(work, "configs"), "--out", out],
        capture_output=True, text=True, timeout=600)
    failures = []
    if result.returncode != EXIT_NON_FINITE:
        failures.append(f"exit code {result.returncode}, expected {EXIT_NON_FINITE}")
    if "fig10: " + CLAIM not in result.stderr:
        failures.append("stderr does not name the undetermined claim: " + result.stderr.strip())
    if "produced non-finite values" in result.stderr:
        failures.append("a trace was not finite: the test no longer isolates the claim check")

    summary_path = os.path.join(out, "summary.json")
    if os.path.isfile(summary_path):
        with open(summary_path, encoding="utf-8") as f:
            summary = json.load(f)
        verdicts = {c["statement"]: c["verdict"] for c in summary["claims"]}
        if verdicts.get(CLAIM) != "undetermined":
            failures.append(f"verdict of the reaching-time claim: {verdicts.get(CLAIM)}")
        sm = summary["experiments"]["fig10"]["sm_0.5"]
        if sm["surface_reaching_time_s"] is not None:
            failures.append(f"surface_reaching_time_s {sm['surface_reaching_time_s']}, not null")
        with open(os.path.join(out, "report.md"), encoding="utf-8") as f:
            report = f.read()
        if f"| {CLAIM} | **undetermined** |" not in report:
            failures.append("report.md does not mark the claim undetermined")
    else:
        failures.append("no summary.json written")

    for message in failures:
        print("FAIL:", message)
    if failures:
        print(result.stdout)
        print(result.stderr, file=sys.stderr)
        return 1
    print("ok: the NaN reaching time leaves its claim undetermined and exits 4")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
