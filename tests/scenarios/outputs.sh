#!/usr/bin/env bash
# Outputs never destroy what a path names (issue 14): a symbolic link is
# followed and stays a link, a device is written and stays a device, two
# outputs naming one file and an output that is the input are refused
# before any work, and when one output fails none of the others appears.
# Usage: outputs.sh WORKDIR SCENARIO_DIR -- DEXCUBE
set -u
work=$1 scn=$2
shift 3
dexcube=$1
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
failures=0
fail() { echo "outputs.sh: $*"; failures=$((failures + 1)); }
# run STATUS MESSAGE-START ARGS...: the status and the start of stderr.
run() {
  local want=$1 msg=$2
  shift 2
  "$dexcube" "$@" >out.txt 2>err.txt
  local status=$?
  [ "$status" -eq "$want" ] || fail "$*: expected status $want, got $status: $(cat err.txt)"
  case "$(head -c ${#msg} err.txt)" in
    "$msg") ;;
    *) fail "$*: stderr does not start with '$msg': $(cat err.txt)" ;;
  esac
}

cp "$scn/orthoglide.toml" in.toml
cp "$scn/uranesx.toml" urane.toml

# A symbolic link is followed: the target gets the result, the link stays.
echo old >target.json
ln -s target.json link.json
run 0 "" check in.toml --json link.json
[ -L link.json ] || fail "--json at a symbolic link replaced the link"
grep -q '"task": "check"' target.json || fail "the link's target did not get the result"

# A character device is written directly and stays a device.
"$dexcube" check in.toml --json /dev/stdout >stdout.txt 2>err.txt || fail "--json /dev/stdout failed: $(cat err.txt)"
grep -q '"task": "check"' stdout.txt || fail "--json /dev/stdout wrote nothing to standard output"
[ -L /dev/stdout ] || [ -c /dev/stdout ] || fail "/dev/stdout is no longer a link or device"
"$dexcube" check in.toml --json /dev/null >/dev/null 2>err.txt || fail "--json /dev/null failed: $(cat err.txt)"
[ -c /dev/null ] || fail "/dev/null is no longer a device"

# A write that fails leaves none of the other outputs behind.
run 1 "dexcube: error: --json /dev/full: cannot write" solve urane.toml --set task.accuracy=0.05 \
  --svg fig.svg --figure-accuracy 0.1 --json /dev/full
[ ! -e fig.svg ] || fail "the SVG stayed although the JSON failed"
[ -c /dev/full ] || fail "/dev/full is no longer a device"

# Refused before any work, with status 2.
run 2 "dexcube: error: --json in.toml: is the scenario file" check in.toml --json in.toml
run 2 "dexcube: error: --json ./in.toml: is the scenario file" solve in.toml --json ./in.toml
cmp -s in.toml "$scn/orthoglide.toml" || fail "the scenario was overwritten"
run 2 "dexcube: error: --svg same.svg: names the same file as --json" solve urane.toml --svg same.svg --json same.svg
ln -s same.svg alias.svg
run 2 "dexcube: error: --svg ./same.svg: names the same file as --json" solve urane.toml --svg ./same.svg --json alias.svg
[ ! -e same.svg ] || fail "a refused run left same.svg"
mkdir adir
run 2 "dexcube: error: --json adir: is a directory" solve urane.toml --json adir
run 2 "dexcube: error: --svg adir: is a directory" solve urane.toml --svg adir
run 2 "dexcube: error: --csv /nonexistent/t.csv: cannot create the result file" \
  solve "$scn/uranesx-sweep.toml" --csv /nonexistent/t.csv
run 2 "dexcube: error: --json adir/x/y.json: cannot create the result file" check in.toml --json adir/x/y.json

# A stale temporary file of a dead process is removed by the next run.
touch .r.json.dexcube-tmp.999999999
run 0 "" check in.toml --json r.json
[ ! -e .r.json.dexcube-tmp.999999999 ] || fail "a stale temporary file was not removed"
[ -f r.json ] || fail "no result r.json"
leftover=$(ls -A | grep dexcube-tmp)
[ -z "$leftover" ] || fail "temporary files left: $leftover"

if [ "$failures" -gt 0 ]; then exit 1; fi
cd / && rm -rf "$work"
echo "outputs.sh: ok"
