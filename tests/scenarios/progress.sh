#!/usr/bin/env bash
# The progress line (issue 10): runs a dexcube command line on a pseudo
# terminal (util-linux `script`) and checks that the progress line is drawn
# and cleared before the summary (MODE loud), or never drawn (MODE quiet,
# for --quiet). Usage: progress.sh loud|quiet -- DEXCUBE ARGS...
# Exits 77 (skipped) without `script`.
set -u
mode=$1
shift 2
command -v script >/dev/null || { echo "progress.sh: no script(1)"; exit 77; }
line=$(printf '%q ' "$@")
out=$(script -qec "$line" /dev/null)
status=$?
fail() { printf 'progress.sh: %s\ncommand: %s\nstatus: %s\noutput:\n%q\n' "$1" "$line" "$status" "$out"; exit 1; }
[ "$status" -eq 0 ] || fail "expected status 0"
esc=$'\033'
if [ "$mode" = loud ]; then
  [[ "$out" == *"boxes done"* ]] || fail "no progress line on a terminal"
  # The last redraw is erased ("\r ESC [K") before the summary starts.
  [[ "$out" == *$'\r'"$esc[K"dexcube\ pave:* ]] || fail "the progress line is not cleared before the summary"
else
  [[ "$out" != *"boxes done"* ]] || fail "--quiet still shows progress"
  [[ "$out" == *"dexcube pave:"* ]] || fail "no summary"
fi
echo "progress.sh: ok ($mode)"
