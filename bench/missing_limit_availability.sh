#!/usr/bin/env bash
# Availability of a plain udp run against `missing_limit`: how often a healthy loopback link
# trips sample_missing (or any fault) on this machine. A missing sample already commands 0 Nm,
# so the limit trades a false trip (the session is lost) against how long the joint may go
# without control before the fault: missing_limit + 1 periods.
#
#   bash bench/missing_limit_availability.sh [RUNS] [SECONDS] [LIMITS...]
#     defaults: 10 runs of 2 s at each of the limits 3 5 10 30
#   BENCH_LOAD=N  also runs N busy loops beside the runs (default 0: the machine as it is)
#
# Prints, per limit: runs, runs that tripped, the first faults seen, and the longest stretch of
# active periods without a fresh sample in any run (from the trace). Not part of CTest: 40 runs
# take about 2 minutes.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SEAFORCE_BUILD_DIR:-$root/build}
seaforce="$build/apps/seaforce/seaforce"
runs=${1:-10}
seconds=${2:-2}
shift $(( $# >= 2 ? 2 : $# ))
limits=("$@")
[[ ${#limits[@]} -gt 0 ]] || limits=(3 5 10 30)
py=/usr/bin/python3
[[ -x "$seaforce" ]] || { echo "missing_limit_availability.sh: build first ($seaforce)" >&2; exit 2; }
work=$(mktemp -d)
load_pids=()
drive_pid=""
cleanup() {
  for p in "${load_pids[@]}"; do kill "$p" 2>/dev/null || true; done
  if [[ -n "$drive_pid" ]]; then kill "$drive_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT
for ((i = 0; i < ${BENCH_LOAD:-0}; ++i)); do
  (while :; do :; done) &
  load_pids+=($!)
done
"$seaforce" keygen "$work/key" >/dev/null
echo "uptime: $(uptime)"
printf '%-14s %5s %8s  %-40s %s\n' missing_limit runs tripped "first faults" "longest gap [periods]"
for limit in "${limits[@]}"; do
  tripped=0
  faults=""
  longest=0
  for ((r = 0; r < runs; ++r)); do
    rm -f "$work/port"
    "$seaforce" drive-sim --key-file "$work/key" --bind 127.0.0.1:0 --port-file "$work/port" \
      --duration $((seconds + 5)) >"$work/drive.log" 2>&1 &
    drive_pid=$!
    for _ in $(seq 100); do [[ -s "$work/port" ]] && break; sleep 0.05; done
    "$seaforce" run --hardware udp --key-file "$work/key" --drive "127.0.0.1:$(cat "$work/port")" \
      --duration "$seconds" --supervisor "missing_limit=$limit" --allow-fault-exit-zero \
      --out "$work/trace.csv" --json "$work/report.json" >"$work/run.log" 2>&1 || {
      echo "run failed:"; cat "$work/run.log"; exit 1; }
    kill "$drive_pid" 2>/dev/null || true
    wait "$drive_pid" 2>/dev/null || true
    drive_pid=""
    read -r first gap < <("$py" - "$work/report.json" "$work/trace.csv" <<'PY'
import csv, json, sys
report = json.load(open(sys.argv[1]))["supervisor"]
first = report["first_fault"] or "-"
gap = run = 0
was_active = False
for row in csv.DictReader(open(sys.argv[2])):
    if row["state"] == "2":
        was_active = True
    if not was_active:
        continue
    run = run + 1 if row["fresh"] == "0" else 0
    gap = max(gap, run)
print(first, gap)
PY
    )
    if [[ "$first" != "-" ]]; then
      tripped=$((tripped + 1))
      faults="$faults $first"
    fi
    ((gap > longest)) && longest=$gap
  done
  printf '%-14s %5s %8s  %-40s %s\n' "$limit" "$runs" "$tripped" "${faults:- none}" "$longest"
done
