#!/usr/bin/env bash
# The step's cost against the number of muscles, the substep and the contact points
# (docs/performance.md "The cost against the muscles, the contacts and the substep"):
# instructions a step counted by valgrind's callgrind on bench_default_scenario, a longer run
# minus a shorter one divided by the steps between them (so the start-up cancels). Writes
# docs/perf/cost.csv and, with gnuplot, docs/images/cost_scaling.png.
# Usage: scripts/perf/cost_table.sh   (after scripts/build.sh; about 10 minutes; callgrind
# counts repeat exactly, so the machine's load does not matter)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bench="$root/build/bench/scenario/bench_default_scenario"
command -v valgrind >/dev/null || { echo "cost_table: valgrind is missing (apt-get install valgrind)" >&2; exit 1; }
[ -x "$bench" ] || { echo "cost_table: $bench is missing (run scripts/build.sh)" >&2; exit 1; }
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
scen="$root/models/scenarios"
# The default scenario with its model swapped (copies in the temporary folder, naming the
# models by absolute path). The walking body locks the ankles' inversion and rotation: its
# copy drops their PD gains.
python3 - "$scen/default.xml" "$T" "$root/models" <<'PY'
import re, sys
src, out, models = sys.argv[1:4]
s = open(src).read()
open(out + "/hab_had.xml", "w").write(s.replace("../deleva_male.xml", models + "/deleva_male_hab_had.xml"))
w = s.replace("../deleva_male.xml", models + "/deleva_male_walking.xml")
w = re.sub(r'\s*<gain coordinate="ankle_[lr]\.(abd|rot)"[^>]*/>', "", w)
open(out + "/walking.xml", "w").write(w)
PY
count() {  # instructions of one bench run: count ARGS...
  valgrind --tool=callgrind --callgrind-out-file="$T/cg.out" "$bench" --runs 1 "$@" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
per_step() {  # per_step LONG SHORT STEPS_BETWEEN ARGS...: M instructions a step
  local long=$1 short=$2 steps=$3
  shift 3
  local a b
  a=$(count --set duration="$long" "$@")
  b=$(count --set duration="$short" "$@")
  python3 -c "print(f'{($a - $b) / $steps / 1e6:.3f}')"
}
window_contacts() {  # window_contacts LONG SHORT ARGS...: mean contact points a step between them
  local long=$1 short=$2
  shift 2
  local a b
  a=$("$bench" --runs 1 --contacts 1 --set duration="$long" "$@" | sed -n 's/^contact points a step: mean \([0-9.]*\).*/\1/p')
  b=$("$bench" --runs 1 --contacts 1 --set duration="$short" "$@" | sed -n 's/^contact points a step: mean \([0-9.]*\).*/\1/p')
  python3 -c "print(f'{($a * $long - $b * $short) / ($long - $short):.1f}')"
}
lying=(--set controller.kp_scale=0 --set fall.stop=false --set platform.size.x=6 --set platform.size.z=6)
out="$root/docs/perf/cost.csv"
base=$(per_step 1 0.5 500)  # the default scenario: 16 muscles, 1 ms, standing
{
  echo "series,x,label,minstr_per_step"
  echo "muscles,16,deleva_male.xml,$base"
  echo "muscles,20,deleva_male_hab_had.xml,$(per_step 1 0.5 500 --scenario "$T/hab_had.xml")"
  echo "muscles,22,deleva_male_walking.xml (4 dofs fewer),$(per_step 1 0.5 500 --scenario "$T/walking.xml")"
  echo "muscles,64,each muscle 4 times (f_max / 4),$(per_step 1 0.5 500 --muscles-times 4)"
  echo "muscles,256,each muscle 16 times (f_max / 16),$(per_step 1 0.5 500 --muscles-times 16)"
  echo "substep,1,1 ms,$base"
  echo "substep,0.5,0.5 ms,$(per_step 1 0.5 1000 --set substep=0.0005)"
  echo "substep,0.25,0.25 ms,$(per_step 1 0.5 2000 --set substep=0.00025)"
  echo "contacts,$(window_contacts 1 0.5),standing (0.5-1 s),$base"
  echo "contacts,$(window_contacts 4 3 "${lying[@]}"),lying (3-4 s),$(per_step 4 3 1000 "${lying[@]}")"
} > "$out.tmp"
mv "$out.tmp" "$out"
echo "cost_table: $out"
cat "$out"
if command -v gnuplot >/dev/null; then
  png="$root/docs/images/cost_scaling.png"
  gnuplot <<GP
set terminal pngcairo size 1500,450 font "sans,11"
set output "$png"
set datafile separator ","
set multiplot layout 1,3 title "vibwalk: instructions a step (callgrind, bench\\\\_default\\\\_scenario)"
set grid
set ylabel "M instructions / step"
set yrange [0:*]
set xlabel "muscles"
set logscale x 2
plot "< grep ^muscles, $out" using 2:4 with linespoints pt 7 lw 2 title "per step"
unset logscale x
set xlabel "substep [ms]"
set y2label "G instructions / simulated s"
set y2tics
set y2range [0:*]
plot "< grep ^substep, $out" using 2:4 axes x1y1 with linespoints pt 7 lw 2 title "per step", \
     "< grep ^substep, $out" using 2:(\$4/\$2) axes x1y2 with linespoints pt 5 lw 2 title "per simulated s"
unset y2tics
unset y2label
set xlabel "contact points (mean a step)"
set xrange [0:12]
plot "< grep ^contacts, $out" using 2:4 with linespoints pt 7 lw 2 title "standing, lying"
unset multiplot
GP
  echo "cost_table: $png"
else
  echo "cost_table: gnuplot is missing, no plot (apt-get install gnuplot)" >&2
fi
