#!/usr/bin/env bash
# Runs one plugin test on an X server of its own (xvfb-run -a) and decides
# from its log, for the tests that render (pvbatch, the paraview GUI):
#
#   peelaway_xvfb_test.sh --log <file> --pass <text> [--timeout <s>]
#       [--retry-on <text>] [--ignore-status] [--clean <folder>] -- <command>...
#
# The test passes when the log (the command's stdout and stderr, also shown)
# has <text>, and, unless --ignore-status, the command exits 0.
#   --timeout    xvfb-run and the command are killed after <s> seconds
#                (pvbatch waits for ever where it finds no display to
#                render with: the timeout turns that into a failure)
#   --retry-on   a failed run whose log has this text is run again, once,
#                on a new server; any other failure stands
#   --clean      removed before the run (a folder the command writes)
set -uo pipefail

log= pass= seconds= retry_on= ignore_status=0 clean=
while [ $# -gt 0 ]; do
  case "$1" in
    --log) log="$2"; shift 2 ;;
    --pass) pass="$2"; shift 2 ;;
    --timeout) seconds="$2"; shift 2 ;;
    --retry-on) retry_on="$2"; shift 2 ;;
    --ignore-status) ignore_status=1; shift ;;
    --clean) clean="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "peelaway_xvfb_test.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
if [ -z "$log" ] || [ -z "$pass" ] || [ $# -eq 0 ]; then
  echo "usage: peelaway_xvfb_test.sh --log <file> --pass <text> [options] -- <command>..." >&2
  exit 2
fi

# -noreset: Xvfb otherwise resets when its last client leaves, and a window
# opened during the reset fails with "bad X server connection".
xvfb=(xvfb-run -a -s "-screen 0 1280x1024x24 -noreset")
[ -z "$seconds" ] || xvfb=(timeout "$seconds" "${xvfb[@]}")
[ -z "$clean" ] || rm -rf "$clean"
mkdir -p "$(dirname "$log")"

attempt=1
while :; do
  "${xvfb[@]}" "$@" 2>&1 | tee "$log"
  status=$?
  passed=0
  if grep -q "$pass" "$log" && { [ "$ignore_status" -eq 1 ] || [ "$status" -eq 0 ]; }; then
    passed=1
  fi
  [ "$passed" -eq 1 ] && exit 0
  if [ "$attempt" -eq 1 ] && [ -n "$retry_on" ] && grep -q "$retry_on" "$log"; then
    echo "== the log has \"$retry_on\": running it again, once, on a new Xvfb"
    attempt=2
    continue
  fi
  echo "== failed (exit status $status); the log is $log" >&2
  exit 1
done
