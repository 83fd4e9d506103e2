#!/usr/bin/env bash
# Issue 17's "re-tune or not" in one command: the walking study's main sweep
# (run_walking_study.sh, SKIP_TRUST=1) on models/scenarios/walking_moving.xml (the controller
# re-tuned on a moving walkway, stage 11), into results/walking_study_moving,
# docs/study/walking_moving/ and docs/images/walking_study_moving_*.png; then
# docs/study/walking_moving/comparison.md: each case beside the still-tuned walking.xml's
# (docs/study/walking/summary_from2s.csv, from run_walking_study.sh) and the values the
# re-tune changed (walking_retune_compare.py). Usage: scripts/study/run_walking_retune.sh
# (after scripts/build.sh and run_walking_study.sh); the same environment as
# run_walking_study.sh.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
py="${PYTHON:-/usr/bin/python3}"
base="$root/docs/study/walking/summary_from2s.csv"
[ -f "$base" ] || { echo "run_walking_retune: $base missing: run run_walking_study.sh first" >&2; exit 2; }
docs="$root/docs/study/walking_moving"
STUDY_OUT="$root/results/walking_study_moving" STUDY_DOCS="$docs" \
  STUDY_IMAGES="$root/docs/images/walking_study_moving" SKIP_TRUST=1 \
  bash "$root/scripts/study/run_walking_study.sh" "$root/models/scenarios/walking_moving.xml"
"$py" "$root/scripts/study/walking_retune_compare.py" "$base" "$docs/summary_from2s.csv" \
  --scenarios "$root/models/scenarios/walking.xml" "$root/models/scenarios/walking_moving.xml" \
  > "$docs/comparison.md"
echo "run_walking_retune: $docs/comparison.md"
