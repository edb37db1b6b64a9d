#!/usr/bin/env bash
# Ctrl-C end to end (issue 10): starts a dexcube command line in the
# background, sends it SIGNAL COUNT times after DELAY seconds, and checks
# how it ended. Usage:
#   interrupt.sh SIGNAL COUNT DELAY JSON -- DEXCUBE ARGS...
# COUNT 1: the run stops like a time limit, exits with status 3 and writes
# JSON with "termination": "interrupted". COUNT 2: the second signal kills
# it (status 128 + signal) and neither JSON nor a temporary file beside it
# is left.
set -u
signal=$1 count=$2 delay=$3 json=$4
shift 5
command="$*"
temps() { ls "$(dirname "$json")/.$(basename "$json").dexcube-tmp."* "$json".tmp.* 2>/dev/null; }
rm -f "$json" $(temps)
# Job control: a background job of a script ignores SIGINT otherwise.
set -m
"$@" --json "$json" >"$json.out" 2>"$json.err" &
pid=$!
sleep "$delay"
kill -s "$signal" "$pid"
if [ "$count" -ge 2 ]; then
  sleep 0.05
  kill -s "$signal" "$pid"
fi
wait "$pid"
status=$?
fail() {
  echo "interrupt.sh: $*"
  echo "command: $command"; echo "status: $status"
  echo "stdout:"; cat "$json.out"; echo "stderr:"; cat "$json.err"
  exit 1
}
if [ "$count" -eq 1 ]; then
  [ "$status" -eq 3 ] || fail "expected status 3 after one $signal"
  [ -f "$json" ] || fail "no JSON result at $json"
  grep -q '"termination": "interrupted"' "$json" || fail "the JSON does not say termination interrupted"
  grep -q 'interrupted' "$json.out" || fail "the summary does not say interrupted"
else
  number=$(kill -l "$signal")
  [ "$status" -eq $((128 + number)) ] || fail "expected death by $signal after two"
  [ ! -e "$json" ] || fail "a killed run left $json"
  [ -z "$(temps)" ] || fail "a killed run left a temporary file: $(temps)"
fi
rm -f "$json" "$json.out" "$json.err"
echo "interrupt.sh: ok ($signal x$count, status $status)"
