#!/usr/bin/env bash
# Wake-up latency and period jitter of the seaforce real-time runner beside cyclictest (Debian's
# rt-tests), measured in one invocation under the same conditions: SCHED_FIFO priority, CPU,
# memory locking and period (333 us, the 3 kHz of the prototype), one after the other so that
# they do not disturb each other. Prints a table [us].
#
#   bash bench/rt_latency.sh [SECONDS]         (default 5; SEAFORCE_BUILD_DIR picks the build)
#
# Rows: cyclictest; `seaforce run --hardware sim`; `seaforce run --hardware udp` against a
# `seaforce drive-sim` process on loopback. cyclictest reports wake-up latency only.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SEAFORCE_BUILD_DIR:-$root/build}
seaforce="$build/apps/seaforce/seaforce"
seconds=${1:-5}
cpu=${RT_LATENCY_CPU:-$(($(nproc) - 1))}
priority=80
interval_us=333
py=/usr/bin/python3
[[ -x "$seaforce" ]] || { echo "rt_latency.sh: build first ($seaforce missing)" >&2; exit 2; }
command -v cyclictest >/dev/null || {
  echo "rt_latency.sh: cyclictest missing (apt-get install rt-tests; scripts/install-deps.sh)" >&2
  exit 2
}
work=$(mktemp -d)
drive_pid=""
cleanup() {
  if [[ -n "$drive_pid" ]] && kill -0 "$drive_pid" 2>/dev/null; then kill "$drive_pid"; fi
  rm -rf "$work"
}
trap cleanup EXIT
loops=$(( seconds * 1000000 / interval_us ))

echo "rt_latency.sh: ${seconds} s each, period ${interval_us} us, SCHED_FIFO ${priority}, CPU ${cpu}"
# The supervisor is told to tolerate a shared machine's stalls, so that the controller keeps
# running (and update() keeps being timed) whatever the latency: this measures, it does not
# protect anything.
tolerant=(--supervisor watchdog_timeout=1 --supervisor missing_limit=1000
          --supervisor repeat_limit=1000 --supervisor max_sequence_gap=1000
          --allow-fault-exit-zero)
cyclictest -m -p "$priority" -a "$cpu" -t 1 -i "$interval_us" -l "$loops" -q -h 20000 \
  --json="$work/cyclictest.json" > /dev/null
"$seaforce" run --hardware sim --duration "$seconds" --priority "$priority" --cpu "$cpu" \
  "${tolerant[@]}" --json "$work/sim.json" > /dev/null
"$seaforce" drive-sim --bind 127.0.0.1:0 --port-file "$work/port" --duration $((seconds + 10)) \
  --priority $((priority - 1)) --quiet &
drive_pid=$!
for _ in $(seq 100); do [[ -s "$work/port" ]] && break; sleep 0.05; done
"$seaforce" run --hardware udp --drive "127.0.0.1:$(cat "$work/port")" --duration "$seconds" \
  --priority "$priority" --cpu "$cpu" "${tolerant[@]}" --json "$work/udp.json" > /dev/null
kill "$drive_pid" && wait "$drive_pid" || true
drive_pid=""

"$py" - "$work" <<'PY'
import json, math, os, sys
work = sys.argv[1]

def cyclictest_row():
    j = json.load(open(os.path.join(work, "cyclictest.json")))
    t = j["thread"]["0"]
    hist = {int(k): v for k, v in t["histogram"].items()}  # 1 us bins, every cycle counted
    total = sum(hist.values())
    def pct(q):
        rank, seen = math.ceil(q * total), 0
        for us in sorted(hist):
            seen += hist[us]
            if seen >= rank:
                return float(us)
        return float(t["max"])
    return dict(name="cyclictest", count=total, mean=float(t["avg"]), p50=pct(0.5),
                p99=pct(0.99), p999=pct(0.999), max=float(t["max"]))

def runner_row(name, file):
    j = json.load(open(os.path.join(work, file)))
    w, p = j["wakeup_latency"], j["period_jitter"]
    return (dict(name=name + " wake-up", count=w["count"], mean=w["mean_us"], p50=w["p50_us"],
                 p99=w["p99_us"], p999=w["p99_9_us"], max=w["max_us"]),
            dict(name=name + " jitter", count=p["count"], mean=p["mean_us"], p50=p["p50_us"],
                 p99=p["p99_us"], p999=p["p99_9_us"], max=p["max_us"]),
            j)

rows = [cyclictest_row()]
for name, file in (("run sim", "sim.json"), ("run udp", "udp.json")):
    wake, jitter, _ = runner_row(name, file)
    rows += [wake, jitter]
print(f"{'[us]':<22}{'samples':>9}{'mean':>9}{'p50':>9}{'p99':>9}{'p99.9':>9}{'max':>10}")
for r in rows:
    print(f"{r['name']:<22}{r['count']:>9}{r['mean']:>9.1f}{r['p50']:>9.1f}{r['p99']:>9.1f}"
          f"{r['p999']:>9.1f}{r['max']:>10.1f}")
for name, file in (("run sim", "sim.json"), ("run udp", "udp.json")):
    j = json.load(open(os.path.join(work, file)))
    rt = j["realtime"]
    print(f"{name}: {j['cycles']} cycles, {j['overruns']} overruns, {j['skipped_periods']} skipped, "
          f"update() mean {j['update_time']['mean_us']:.2f} us max {j['update_time']['max_us']:.1f} us, "
          f"cycle mean {j['cycle_time']['mean_us']:.1f} us; SCHED_FIFO {rt['sched_fifo']}, "
          f"CPU {rt['cpu']}, mlock {rt['memory_locked']}; supervisor {j['supervisor']['final_state']}, "
          f"samples missing {j['supervisor']['missing']}")
PY
