#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (ASan + UBSan) into build-fuzz/ and runs each
# for SECONDS (default 30; CI's step, at most 60) on its committed seed corpus. New inputs
# go to a scratch folder, never into the repository. A crash, leak or timeout fails.
# Usage: scripts/fuzz.sh [SECONDS]          (docs/testing.md "Fuzzing")
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-30}"
"$root/scripts/setup.sh"
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVIBWALK_FUZZ=ON -DVIBWALK_BUILD_GUI=OFF -DVIBWALK_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer" >/dev/null
targets=(fuzz_model_loader fuzz_scenario_loader fuzz_set)
cmake --build "$root/build-fuzz" -j"$(nproc)" --target "${targets[@]}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# Seeds: the bundled models for the model loader, the bundled scenarios and the
# hand-written edge cases for the scenario loader, --set lines for --set.
declare -A seeds=(
  [fuzz_model_loader]="$root/models"
  [fuzz_scenario_loader]="$root/models/scenarios $root/tests/fuzz/corpus/scenario"
  [fuzz_set]="$root/tests/fuzz/corpus/set"
)
for t in "${targets[@]}"; do
  mkdir -p "$scratch/$t"
  echo "fuzz: $t for ${seconds} s"
  status=0
  # shellcheck disable=SC2086
  (cd "$scratch" && "$root/build-fuzz/tests/fuzz/$t" "$scratch/$t" ${seeds[$t]} \
    -max_total_time="$seconds" -max_len=60000 -timeout=20 -rss_limit_mb=2048 \
    -artifact_prefix="$scratch/$t-" -print_final_stats=1) >"$scratch/$t.log" 2>&1 || status=$?
  grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb)" "$scratch/$t.log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 60 "$scratch/$t.log"
    cp "$scratch/$t-"* "$root/build-fuzz/" 2>/dev/null || true
    echo "fuzz: $t failed (exit $status); the input is kept in build-fuzz/ ($t-*)"
    exit 1
  fi
done
