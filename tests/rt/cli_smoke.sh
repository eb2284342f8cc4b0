#!/usr/bin/env bash
# End-to-end test of `seaforce run` and `seaforce drive-sim` as a user runs them: the sim backend,
# the udp backend against a drive-sim process with injected packet faults (all counted), a
# sensor fault through the CLI and the exit code of a run that ends in fault, an outage that must
# command nothing, live commands on standard input, --watch taking only the controller section,
# and the exit codes of bad configurations and options. Every wait is bounded; only loopback
# addresses are used.
# Usage: cli_smoke.sh /path/to/seaforce
set -euo pipefail
seaforce=${1:?usage: cli_smoke.sh SEAFORCE_BINARY}
py=/usr/bin/python3
work=$(mktemp -d)
drive_pid=""
cleanup() {
  if [[ -n "$drive_pid" ]] && kill -0 "$drive_pid" 2>/dev/null; then kill "$drive_pid"; fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "cli_smoke: FAIL: $*" >&2; exit 1; }
check() {  # check FILE PYTHON_EXPRESSION_ON_j
  "$py" -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$1" \
    || fail "$1: $2"
}

# 1. sim backend, with a trace.
"$seaforce" run --hardware sim --duration 0.5 --out "$work/trace.csv" --json "$work/sim.json" \
  --supervisor watchdog_timeout=1 > "$work/sim.txt"
check "$work/sim.json" 'j["hardware"]=="sim" and j["cycles"]+j["skipped_periods"]==1500'
check "$work/sim.json" 'j["wakeup_latency"]["count"]==j["cycles"] and j["update_time"]["count"]>0'
check "$work/sim.json" 'j["trace"]["records"]==j["cycles"]'
rows=$(($(wc -l < "$work/trace.csv") - 1))
[[ "$rows" -gt 1000 ]] || fail "trace has $rows rows"
grep -q "wake-up latency" "$work/sim.txt" || fail "no latency table printed"

# 2. udp backend against drive-sim with packet faults in both directions, in a session keyed
# with a key made here.
"$seaforce" keygen "$work/key" > /dev/null
[[ $(stat -c %a "$work/key") == 600 ]] || fail "keygen wrote mode $(stat -c %a "$work/key")"
"$seaforce" drive-sim --key-file "$work/key" --bind 127.0.0.1:0 --port-file "$work/port" --duration 8 \
  --loss 0.02 --duplicate 0.02 --corrupt 0.02 --command-corrupt 0.02 --seed 11 \
  --json "$work/drive.json" > "$work/drive.txt" &
drive_pid=$!
for _ in $(seq 100); do [[ -s "$work/port" ]] && break; sleep 0.05; done
[[ -s "$work/port" ]] || fail "drive-sim did not start"
"$seaforce" run --hardware udp --drive "127.0.0.1:$(cat "$work/port")" --duration 1 \
  --key-file "$work/key" --json "$work/udp.json" --supervisor watchdog_timeout=1 --supervisor missing_limit=1000 \
  --supervisor repeat_limit=1000 --supervisor max_sequence_gap=1000 --allow-fault-exit-zero \
  > "$work/udp.txt"
kill -TERM "$drive_pid"
for _ in $(seq 100); do kill -0 "$drive_pid" 2>/dev/null || break; sleep 0.05; done
wait "$drive_pid" || fail "drive-sim exited with an error"
drive_pid=""
check "$work/udp.json" 'j["hardware"]=="udp" and j["link"]["accepted"]>0'
check "$work/udp.json" 'j["link"]["dropped"]["bad_checksum"]+j["link"]["dropped"]["wrong_size"]+j["link"]["dropped"]["bad_magic"]+j["link"]["dropped"]["wrong_version"]+j["link"]["dropped"]["wrong_type"]==j["link"]["dropped_total"]>0'
check "$work/udp.json" 'j["link"]["duplicates"]>0 and j["link"]["lost"]>0'
check "$work/drive.json" 'j["feedback_faults"]["corrupted"]>0 and j["commands"]["dropped_total"]==j["command_faults"]["corrupted"]>0'
check "$work/drive.json" 'j["commands"]["accepted"]>0'
check "$work/udp.json" 'j["link"]["sessions"]==1 and j["link"]["dropped"]["bad_tag"]==0'
check "$work/drive.json" 'j["handshakes"]["sessions"]==1 and j["handshakes"]["closes"]==1'

# 3. A sensor fault through the CLI trips its fault; a run that ends in fault exits 3
#    (apps/seaforce/exit_codes.hpp) and still writes its report; --allow-fault-exit-zero exits 0.
set +e
"$seaforce" run --hardware sim --duration 0.5 --inject encoder_spike@900+10=100000 \
  --supervisor watchdog_timeout=1 --json "$work/fault.json" > /dev/null 2> "$work/fault.err"
code=$?
set -e
[[ $code -eq 3 ]] || fail "a run ending in fault exited $code (expected 3)"
grep -q "^seaforce: error: the run ended in fault" "$work/fault.err" || fail "no fault error line"
check "$work/fault.json" 'j["supervisor"]["first_fault"]=="encoder_spike" and j["supervisor"]["final_state"]=="fault"'
"$seaforce" run --hardware sim --duration 0.5 --inject encoder_spike@900+10=100000 \
  --supervisor watchdog_timeout=1 --allow-fault-exit-zero > /dev/null 2>&1 \
  || fail "--allow-fault-exit-zero did not exit 0"

# 3b. An outage of 0.2 s under the damping reaction: no period without fresh feedback commands
#     a torque, and the reaction stays within its cap.
set +e
"$seaforce" run --hardware sim --duration 0.5 --inject drop@600+600 --supervisor watchdog_timeout=1 \
  --out "$work/drop.csv" --json "$work/drop.json" > /dev/null 2>&1
code=$?
set -e
[[ $code -eq 3 ]] || fail "the outage run exited $code (expected 3)"
check "$work/drop.json" 'j["supervisor"]["first_fault"]=="sample_missing" and j["reaction"]["max_abs_torque_nm"]<=0.3'
"$py" - "$work/drop.csv" <<'PY' || fail "a torque was commanded without fresh feedback"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
stale = [r for r in rows if r["fresh"] == "0" and int(r["cycle"]) >= 600]
assert len(stale) >= 500, len(stale)
assert all(float(r["tau_command"]) == 0.0 for r in stale), "non-zero torque on held data"
PY

# 4. Live commands: a retune and an early stop.
{ sleep 0.3; printf 'status\nset controller.switching_gain=0.3\nset plant.spring_stiffness=2\n'
  sleep 0.3; printf 'stop\n'; } |
  "$seaforce" run --hardware sim --duration 20 --commands --supervisor watchdog_timeout=1 \
    --allow-fault-exit-zero --json "$work/live.json" > "$work/live.txt" 2> "$work/live.err"
check "$work/live.json" 'j["parameter_updates"]==1 and 0<j["cycles"]<60000'
grep -q "only controller" "$work/live.err" || fail "a plant change while running was not refused"

# 4b. --watch applies only the controller: section. The plant's stiffness and the controller's
#     switching gain are edited while the run goes on: the new gain is taken, the controller's
#     nominal stiffness stays where it was (the plant edit is reported as ignored).
cat > "$work/watched.yaml" <<'YAML'
plant:
  spring_stiffness: 1.04
controller:
  switching_gain: 0.5
YAML
mkfifo "$work/commands"
"$seaforce" run --config "$work/watched.yaml" --hardware sim --duration 30 --watch --commands \
  --supervisor watchdog_timeout=1 --allow-fault-exit-zero --json "$work/watch.json" \
  < "$work/commands" \
  > "$work/watch.txt" 2> "$work/watch.err" &
watch_pid=$!
exec 3> "$work/commands"
for _ in $(seq 100); do grep -q "for 30 s" "$work/watch.txt" 2>/dev/null && break; sleep 0.05; done
sleep 0.3  # the file's new time stamp must differ from the one read at the start
printf 'plant:\n  spring_stiffness: 1.5\ncontroller:\n  switching_gain: 0.4\n' > "$work/edit.yaml"
mv "$work/edit.yaml" "$work/watched.yaml"
for _ in $(seq 100); do grep -q "reloaded" "$work/watch.txt" && break; sleep 0.05; done
printf 'stop\n' >&3
exec 3>&-
wait "$watch_pid" || fail "the watched run failed: $(cat "$work/watch.err")"
grep -q "reloaded the controller" "$work/watch.txt" || fail "--watch did not reload"
grep -q "only the controller: section is applied" "$work/watch.err" \
  || fail "the ignored plant edit was not reported"
check "$work/watch.json" 'j["parameter_updates"]==1 and j["final_controller"]["parameter_version"]==1'
check "$work/watch.json" 'j["final_controller"]["nominal"]["spring_stiffness"]==1.04'

# 5. Bad configurations and options exit 2 with one error line.
expect_usage() {
  set +e
  "$seaforce" "$@" > /dev/null 2> "$work/err"
  local c=$?
  set -e
  [[ $c -eq 2 ]] || fail "'$*' exit code $c (expected 2)"
  grep -q "^seaforce: error:" "$work/err" || fail "'$*' printed no error line"
}
expect_usage run --hardware ethercat --duration 0.1
expect_usage run --hardware udp --drive 10.0.0.1:47300 --duration 0.1 --key-file "$work/key"
expect_usage run --hardware sim --duration 0.1 --supervisor missing_limt=3
expect_usage run --hardware sim --duration 0.1 --inject spike@1
expect_usage drive-sim --loss 2 --duration 0.1 --key-file "$work/key"
# Key files: required for udp, refused when missing, short or readable by others; never
# overwritten.
expect_usage run --hardware udp --duration 0.1
expect_usage run --hardware sim --duration 0.1 --key-file "$work/key"
expect_usage drive-sim --duration 0.1
expect_usage drive-sim --duration 0.1 --key-file "$work/missing.key"
printf '0123\n' > "$work/short.key"; chmod 600 "$work/short.key"
expect_usage drive-sim --duration 0.1 --key-file "$work/short.key"
cp "$work/key" "$work/open.key"; chmod 644 "$work/open.key"
expect_usage run --hardware udp --duration 0.1 --key-file "$work/open.key"
grep -q "group or others" "$work/err" || fail "a world-readable key file was not refused as such"
expect_usage keygen "$work/key"
expect_usage run --hardware sim --duration -1
expect_usage run --hardware sim --duration 0.1 --priority 200
expect_usage run --hardware sim --duration 0.1 --cpu 99
expect_usage run --hardware sim --duration 0.1 --cpu -3
expect_usage run --hardware udp --drive 127.0.0.1:0 --duration 0.1 --key-file "$work/key"
expect_usage run --hardware sim --duration 0.1 --out "$work/same" --json "$work/same"
expect_usage run --hardware sim --duration 0.1 --watch
expect_usage run --hardware sim --duration 0.1 --trace-format hdf5
expect_usage run --hardware sim --duration 0.1 --trace-format xml --out "$work/t.xml"
echo "cli_smoke: 7 passed, 0 failed"
