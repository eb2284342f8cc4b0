#!/usr/bin/python3
"""Runs `seaforce pil` for every controller kind on both targets and writes docs/embedded.md's
measured table between its markers (<!-- pil-table --> ... <!-- /pil-table -->), from the
pil.json files the runs wrote: nothing in the table is typed by hand.

    /usr/bin/python3 scripts/pil_table.py [--seaforce build/apps/seaforce/seaforce]
                                          [--duration 3] [--m4-duration 1] [--out out/pil-table]

Each kind runs on configs/sine_hold_release.yaml, the adaptive law on configs/impact.yaml: the
whole 3 s on the Cortex-M7, 1 s on the Cortex-M4 (its software doubles make no difference to the
comparison, and each PIL period costs about 4 ms of wall-clock time through the emulated UART)."""
import argparse
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def kinds(seaforce):
    out = subprocess.run([seaforce, "controllers"], check=True, capture_output=True, text=True)
    return [line.split()[0] for line in out.stdout.splitlines() if line and not line[0].isspace()
            and line.split()[0].isidentifier()]


def run(seaforce, kind, target, duration, out):
    config = ROOT / "configs" / ("impact.yaml" if kind == "adaptive" else "sine_hold_release.yaml")
    folder = out / f"{kind}-{target}"
    cmd = [seaforce, "pil", "--config", str(config), "--controller", kind, "--target", target,
           "--out", str(folder), "--quiet"]
    if float(duration) < 3.0:
        # The hand lets go at 1.4 s of the 3 s scenarios: earlier in a shorter run.
        cmd += ["--set", f"human.release_time={float(duration) / 2}"]
    cmd += ["--set", f"sim.duration={duration}"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode not in (0, 5):
        sys.exit(f"pil_table: {' '.join(cmd)} failed ({done.returncode}): {done.stderr}")
    return json.loads((folder / "pil.json").read_text()), config.name


def table(rows):
    head = ("| kind | target | scenario | periods | tau_m bit-identical | max abs difference [Nm] "
            "| update() instructions mean / max | stack [B] | flash [B] | RAM [B] |\n"
            "|---|---|---|---|---|---|---|---|---|---|\n")
    body = ""
    for kind, target, config, p in rows:
        ins = p["update_instructions"]
        size = p["firmware_size"]
        body += (f"| {kind} | {target} | {config} | {p['samples']} | "
                 f"{'yes' if p['bit_identical'] else 'NO'} | {p['max_abs_tau_m_difference']:.3g} | "
                 f"{ins['mean']:.0f} / {ins['max']:.0f} | {p['update_stack_bytes']} | "
                 f"{size['flash_bytes']} | {size['ram_bytes']} |\n")
    return head + body


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seaforce", default=str(ROOT / "build/apps/seaforce/seaforce"))
    parser.add_argument("--duration", default="3")
    parser.add_argument("--m4-duration", default="1")
    parser.add_argument("--out", default=str(ROOT / "out/pil-table"))
    parser.add_argument("--doc", default=str(ROOT / "docs/embedded.md"))
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    rows = []
    for target in ("m7", "m4"):
        for kind in kinds(args.seaforce):
            duration = args.duration if target == "m7" else args.m4_duration
            p, config = run(args.seaforce, kind, target, duration, out)
            rows.append((kind, target, config, p))
            print(f"{kind} {target}: identical {p['bit_identical']}, "
                  f"{p['update_instructions']['mean']:.0f} instructions", flush=True)
    doc = pathlib.Path(args.doc)
    text = doc.read_text()
    start, end = "<!-- pil-table -->\n", "<!-- /pil-table -->"
    i, j = text.index(start) + len(start), text.index(end)
    doc.write_text(text[:i] + table(rows) + text[j:])


if __name__ == "__main__":
    main()
