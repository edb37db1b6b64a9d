#!/usr/bin/env bash
# Outputs that cannot be written fail plainly (issue 18): a FIFO with no
# reader never blocks the run, a pipe whose reader exited is an error (no
# SIGPIPE death, no temporary file left), a lost standard output fails
# check, eval and solve, a replaced file keeps its mode (and owner), a file
# the user could not write is refused, names up to NAME_MAX work, and
# running out of memory names task.max_memory with exit status 3.
# Usage: output_streams.sh WORKDIR SCENARIO_DIR -- DEXCUBE
set -u
work=$1 scn=$2
shift 3
dexcube=$1
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
failures=0
fail() { echo "output_streams.sh: $*"; failures=$((failures + 1)); }
# expect WHAT STATUS WANT MESSAGE-START FILE: the status, and the start of FILE.
expect() {
  local what=$1 status=$2 want=$3 msg=$4 file=$5
  [ "$status" -eq "$want" ] || fail "$what: expected status $want, got $status: $(head -c 400 "$file")"
  case "$(head -c ${#msg} "$file")" in
    "$msg") ;;
    *) fail "$what: $file does not start with '$msg': $(head -c 400 "$file")" ;;
  esac
}
# no_temps WHAT: no temporary file (nor result) left in out/.
no_temps() {
  local left
  left=$(ls -A out)
  [ -z "$left" ] || fail "$1: left in out/: $left"
}

cp "$scn/orthoglide.toml" in.toml
cp "$scn/uranesx.toml" urane.toml
mkdir out
fast=(--set task.accuracy=0.05)

# ---- lost standard output: status 1, a message, no result file --------------
"$dexcube" check in.toml --json out/r.json >/dev/full 2>err.txt
expect "check >/dev/full" $? 1 "dexcube: error: standard output: cannot write the summary" err.txt
no_temps "check >/dev/full"
"$dexcube" eval in.toml --at 0,0,0 >/dev/full 2>err.txt
expect "eval >/dev/full" $? 1 "dexcube: error: standard output: cannot write the summary" err.txt
"$dexcube" solve urane.toml "${fast[@]}" --json out/r.json >/dev/full 2>err.txt
expect "solve >/dev/full" $? 1 "dexcube: error: standard output: cannot write the summary" err.txt
no_temps "solve >/dev/full"
"$dexcube" --version >/dev/full 2>err.txt
expect "--version >/dev/full" $? 1 "dexcube: error: standard output: cannot write" err.txt
"$dexcube" help solve >/dev/full 2>err.txt
expect "help solve >/dev/full" $? 1 "dexcube: error: standard output: cannot write" err.txt
# With --json - the summary goes to standard error and the JSON is the output.
"$dexcube" check in.toml --json - >/dev/full 2>err.txt
expect "check --json - >/dev/full" $? 1 "" err.txt
grep -q "dexcube: error: --json -: cannot write to standard output" err.txt ||
  fail "check --json - >/dev/full: no message: $(cat err.txt)"
for cmd in "check in.toml" "eval in.toml --at 0,0,0" "solve urane.toml ${fast[*]}"; do
  # shellcheck disable=SC2086
  "$dexcube" $cmd --json out/r.json >&- 2>err.txt
  expect "$cmd >&-" $? 1 "dexcube: error: standard output is closed" err.txt
  no_temps "$cmd >&-"
done
# A closed standard error is /dev/null's, never an output's descriptor.
"$dexcube" check in.toml --json out/r.json >/dev/null 2>&-
[ $? -eq 0 ] || fail "check 2>&-: failed"
grep -q '^{' out/r.json || fail "check 2>&-: the JSON is not JSON: $(head -c 200 out/r.json)"
rm -f out/r.json

# ---- a pipe whose reader exited: status 1, no SIGPIPE, no temporary file ----
{ sleep 0.5; "$dexcube" solve urane.toml "${fast[@]}" --json out/r.json --svg out/f.svg 2>err.txt; echo $? >rc.txt; } | true
expect "solve | (reader gone)" "$(cat rc.txt)" 1 "dexcube: error: standard output: cannot write the summary" err.txt
grep -q "Broken pipe" err.txt || fail "solve | (reader gone): the message does not say Broken pipe: $(cat err.txt)"
no_temps "solve | (reader gone)"
{ sleep 0.5; "$dexcube" check in.toml --json - 2>err.txt; echo $? >rc.txt; } | true
expect "check --json - | (reader gone)" "$(cat rc.txt)" 1 "" err.txt
grep -q "Broken pipe" err.txt || fail "check --json - | (reader gone): no Broken pipe: $(cat err.txt)"
{ sleep 0.5; "$dexcube" check in.toml --json /dev/stdout >/dev/null 2>err.txt; echo $? >rc.txt; } | true
[ "$(cat rc.txt)" -eq 0 ] || fail "check --json /dev/stdout >/dev/null: $(cat err.txt)"

# ---- 3-D figures, written as they are made -----------------------------------
# Through a FIFO (a device: its parts kept, then written at the end) the
# streamed files are the same bytes as the files renamed into place.
mkfifo fig_fifo
cat fig_fifo >streamed.obj &
"$dexcube" pave urane.toml "${fast[@]}" --obj fig_fifo >/dev/null 2>err.txt
expect "pave --obj FIFO" $? 0 "" err.txt
wait
"$dexcube" pave urane.toml "${fast[@]}" --obj out/f.obj --vtk out/f.vtu >/dev/null 2>err.txt
expect "pave --obj FILE" $? 0 "" err.txt
[ -s streamed.obj ] && cmp -s streamed.obj out/f.obj || fail "pave --obj: the FIFO's bytes differ from the file's"
rm -f fig_fifo out/f.obj out/f.vtu
# Nothing is left when the run is refused before it starts (and, below,
# when a FIFO without a reader fails it after the streamed --obj is
# written to its temporary file).
"$dexcube" pave urane.toml "${fast[@]}" --obj out/g.obj --vtk out/g.vtk --json /nonexistent/r.json >/dev/null 2>err.txt
expect "pave --obj, --json unwritable" $? 2 "dexcube: error: --json /nonexistent/r.json" err.txt
no_temps "pave --obj, --json unwritable"

# ---- FIFOs ---------------------------------------------------------------------
mkfifo fifo
# A reader that is there: the result goes through.
cat fifo >got.json &
"$dexcube" check in.toml --json fifo >/dev/null 2>err.txt
expect "check --json FIFO (reader)" $? 0 "" err.txt
wait
grep -q '"task": "check"' got.json || fail "the FIFO's reader did not get the result"
# A reader that comes within the wait.
(sleep 1; cat fifo >got2.json) &
"$dexcube" check in.toml --json fifo >/dev/null 2>err.txt
expect "check --json FIFO (late reader)" $? 0 "" err.txt
wait
grep -q '"task": "check"' got2.json || fail "the late reader did not get the result"
# No reader: a bounded wait, then status 1, and the other outputs not written.
start=$(date +%s)
"$dexcube" solve urane.toml "${fast[@]}" --json fifo --svg out/f.svg --obj out/f.obj >/dev/null 2>err.txt
expect "solve --json FIFO (no reader)" $? 1 "dexcube: error: --json fifo: no process opened the FIFO for reading within 5 s" err.txt
[ $(($(date +%s) - start)) -le 15 ] || fail "solve --json FIFO (no reader) took more than 15 s"
no_temps "solve --json FIFO (no reader)"
# The first SIGTERM ends the wait at once. The summary is flushed to
# sum.txt just before the outputs are written: then the run is waiting.
"$dexcube" solve urane.toml "${fast[@]}" --json fifo --quiet >sum.txt 2>err.txt &
pid=$!
for _ in $(seq 1 100); do
  [ -s sum.txt ] && break
  sleep 0.1
done
sleep 0.3
start=$(date +%s%N)
kill -TERM "$pid"
wait "$pid"
status=$?
elapsed=$((($(date +%s%N) - start) / 1000000))
expect "solve --json FIFO, SIGTERM" $status 1 "dexcube: error: --json fifo: interrupted while waiting for a reader" err.txt
[ "$elapsed" -lt 2000 ] || fail "solve --json FIFO: SIGTERM took $elapsed ms to end the wait"

# ---- replacing a file keeps its mode; a file we could not write is refused --
echo old >out/private.json
chmod 0600 out/private.json
"$dexcube" check in.toml --json out/private.json >/dev/null 2>err.txt || fail "--json private.json: $(cat err.txt)"
[ "$(stat -c %a out/private.json)" = 600 ] || fail "a 0600 file became $(stat -c %a out/private.json)"
grep -q '"task": "check"' out/private.json || fail "the 0600 file was not replaced"
echo keep >out/ro.json
chmod 0444 out/ro.json
"$dexcube" solve urane.toml --json out/ro.json >/dev/null 2>err.txt
expect "--json read-only" $? 2 "dexcube: error: --json out/ro.json: the file exists and is not writable by this user (mode 0444" err.txt
[ "$(cat out/ro.json)" = keep ] || fail "the read-only file was changed"
rm -f out/ro.json out/private.json
if [ "$(id -u)" -eq 0 ] && id nobody >/dev/null 2>&1; then
  # Another user's file: refused unless its mode lets us write it, and
  # then replaced with its owner kept (root may chown).
  echo keep >out/theirs.json
  chown nobody out/theirs.json
  chmod 0644 out/theirs.json
  "$dexcube" check in.toml --json out/theirs.json >/dev/null 2>err.txt
  expect "--json another user's 0644 file" $? 2 "dexcube: error: --json out/theirs.json: the file exists and is not writable by this user (mode 0644, owner uid $(id -u nobody))" err.txt
  [ "$(cat out/theirs.json)" = keep ] || fail "another user's file was changed"
  chmod 0666 out/theirs.json
  "$dexcube" check in.toml --json out/theirs.json >/dev/null 2>err.txt || fail "--json 0666 file: $(cat err.txt)"
  [ "$(stat -c %U:%a out/theirs.json)" = nobody:666 ] || fail "owner and mode became $(stat -c %U:%a out/theirs.json)"
  rm -f out/theirs.json
fi

# ---- names up to NAME_MAX ---------------------------------------------------------
name236=$(printf 'a%.0s' $(seq 1 231)).json
name255=$(printf 'b%.0s' $(seq 1 250)).json
name256=$(printf 'c%.0s' $(seq 1 251)).json
"$dexcube" check in.toml --json "out/$name236" >/dev/null 2>err.txt || fail "a 236-byte name: $(cat err.txt)"
"$dexcube" solve urane.toml "${fast[@]}" --json "out/$name255" --svg "out/${name255%.json}.svg" >/dev/null 2>err.txt ||
  fail "a 255-byte name: $(cat err.txt)"
[ -f "out/$name236" ] && [ -f "out/$name255" ] && [ -f "out/${name255%.json}.svg" ] || fail "a long name was not written"
leftover=$(ls -A out | grep dexcube-tmp)
[ -z "$leftover" ] || fail "temporary files left: $leftover"
rm -f out/*
"$dexcube" check in.toml --json "out/$name256" >/dev/null 2>err.txt
expect "a 256-byte name" $? 2 "dexcube: error: --json out/$name256: the file name is 256 bytes long; expected at most 255" err.txt
no_temps "a 256-byte name"

# ---- out of memory: status 3, naming task.max_memory --------------------------------
# (not under AddressSanitizer, which reserves far more address space than
# the limit)
if ! grep -qa __asan_init "$dexcube"; then
  (ulimit -v 800000 && exec "$dexcube" pave "$scn/orthoglide-pave.toml" --set task.accuracy=0.0002 --threads 1 \
     --set task.max_memory=100000000000 --json out/p.json >/dev/null 2>err.txt)
  expect "pave out of memory" $? 3 "dexcube: error: $scn/orthoglide-pave.toml: out of memory (std::bad_alloc) while running the task, within task.max_memory = 100000000000 bytes" err.txt
  no_temps "pave out of memory"
fi

if [ "$failures" -gt 0 ]; then exit 1; fi
cd / && rm -rf "$work"
echo "output_streams.sh: ok"
