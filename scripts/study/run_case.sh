#!/usr/bin/env bash
# One study case for run_study.sh: runs the shell command line $1 (a vibwalk-run call) and
# prints vibwalk-run's last line. Exit 0 (finished) and 4 (fell, docs/cli.md) are results;
# any other exit code is reported as "case stopped (exit N): COMMAND".
set -uo pipefail
out="$(bash -c "$1" 2>&1)"
rc=$?
printf '%s\n' "$out" | tail -n 1
case $rc in
  0 | 4) ;;
  *) echo "case stopped (exit $rc): $1" ;;
esac
