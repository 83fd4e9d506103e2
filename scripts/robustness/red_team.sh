#!/usr/bin/env bash
# The red-team cases of docs/testing.md "Red team": each runs vibwalk-run once, hostile or
# hurried, and prints one line: case | exit code | what held (the first error line, or
# the run's end). 33 cases, about a minute on 2 cores.
# Usage: scripts/robustness/red_team.sh   (after scripts/build.sh)
set -uo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
run="${VIBWALK_RUN:-$root/build/src/cli/vibwalk-run}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
model="$root/models/deleva_male.xml"
scenario() {  # scenario NAME EXTRA-XML: a 0.02 s scenario on the default model
  printf '<vibwalk_scenario name="%s" version="1">\n  <model file="%s"/>\n  <simulation duration="0.02"/>\n  <record rate="200" channels="com.* VAS_L.* grf.*"/>\n%s</vibwalk_scenario>\n' \
    "$1" "$model" "$2" >"$1.xml"
  echo "$work/$1.xml"
}
report() {  # report CASE EXIT STDERR-FILE OUT-DIR
  local what
  what="$(grep -m1 -E 'error:|vibwalk-run: (finished|diverged|interrupted|failed)' "$3" | cut -c1-150)"
  local complete=""
  [ -f "$4/summary.json" ] && complete=" complete=$(grep -m1 -o '"complete": [a-z]*' "$4/summary.json" | cut -d' ' -f2)"
  local nan=""
  [ -f "$4/channels.csv" ] && grep -qiE 'nan|inf' "$4/channels.csv" && nan=" NON-FINITE IN CSV"
  printf '%s | %s | %s%s%s\n' "$1" "$2" "${what/$work\//}" "$complete" "$nan"
}
case_run() {  # case_run CASE ARGS...
  local name="$1"; shift
  rm -rf out; "$run" "$@" >stdout 2>stderr; local rc=$?
  report "$name" "$rc" stderr out
}
ok="$(scenario ok '')"
case_run "plain run" "$ok" --out out
case_run "duration=1e16" "$ok" --out out --set duration=1e16
case_run "record.rate=1e-300" "$ok" --out out --set record.rate=1e-300
case_run "--video 1e9" "$ok" --out out --video 1e9
case_run "subject.height=1e300" "$ok" --out out --set subject.height=1e300
case_run "subject.mass=1e308" "$ok" --out out --set subject.mass=1e308
case_run "constants.K=1e308" "$ok" --out out --set constants.K=1e308
case_run "muscle.VAS_L.f_max=1e308" "$ok" --out out --set muscle.VAS_L.f_max=1e308
case_run "joint.*.stiffness=1e308" "$ok" --out out --set 'joint.*.stiffness=1e308'
case_run "--set Latin-1 value" "$ok" --out out --set "platform.amplitude=1$(printf '\xe9')"
case_run "--set without =" "$ok" --out out --set platform.amplitude
case_run "excitation phase 1e308" "$(scenario phase '  <excitations default="0"><excitation muscle="VAS_L" kind="sine" offset="0.5" amplitude="0.5" frequency="1" phase="1e308"/></excitations>
')" --out out
printf '<vibwalk_scenario name="caf\xe9" version="1"/>\n' >latin1.xml
case_run "Latin-1 scenario name" "$work/latin1.xml" --out out
: >empty.xml
case_run "empty scenario" "$work/empty.xml" --out out
case_run "empty model (--describe)" --describe "$work/empty.xml"
case_run "missing model (--describe)" --describe "$work/none.xml"
case_run "folder as model (--describe)" --describe "$work"
case_run "/dev/zero as scenario" /dev/zero --out out
mkfifo fifo.xml
case_run "FIFO as scenario" "$work/fifo.xml" --out out
sed "s#$model#/dev/zero#" "$ok" >devmodel.xml
case_run "scenario names /dev/zero as model" "$work/devmodel.xml" --out out
head -c 70000000 /dev/zero | tr '\0' ' ' >big.xml
case_run "70 MB scenario" "$work/big.xml" --out out
case_run "platform CSV is /dev/zero" "$(scenario pcsv '  <platform motion="csv" file="/dev/zero"/>
')" --out out
sed -e 's/<segment name="head"/<segment name="kopf"/' -e 's/child="head"/child="kopf"/' "$model" >kopf.xml
sed -e "s#$model#$work/kopf.xml#" -e 's#</vibwalk_scenario>#  <platform motion="sine" amplitude="0.001" frequency="2"/>\n</vibwalk_scenario>#' "$ok" >kopf_s.xml
case_run "model without a 'head' segment" "$work/kopf_s.xml" --out out
# Output folders.
mkdir -p shared && "$run" "$ok" --out shared >/dev/null 2>&1
ln -sf "$work/victim" shared/channels.csv.part; echo keep >victim
rm -rf out; "$run" "$ok" --out shared >stdout 2>stderr; rc=$?
report "planted channels.csv.part symlink" "$rc" stderr shared
echo "    victim after: $(cat victim)"
touch shared/snapshot_9.000.png shared/notes.txt; mkdir -p shared/frames
"$run" "$ok" --out shared >stdout 2>stderr; rc=$?
report "reused folder (old snapshot, frames/, notes.txt)" "$rc" stderr shared
echo "    left: $(ls -A shared | tr '\n' ' ')"
long="$(printf '<vibwalk_scenario name="long" version="1">\n  <model file="%s"/>\n  <simulation duration="600"/>\n  <record rate="200" channels="com.*"/>\n</vibwalk_scenario>\n' "$model" >long.xml; echo "$work/long.xml")"
"$run" "$long" --out two >/dev/null 2>&1 & first=$!
for _ in $(seq 100); do [ -f two/channels.csv.part ] && break; sleep 0.05; done
"$run" "$ok" --out two >stdout 2>stderr; rc=$?
report "second run into a folder in use" "$rc" stderr /nonexistent
for sig in HUP QUIT TERM INT; do
  kill -"$sig" "$first" 2>/dev/null; wait "$first"; rc=$?
  report "SIG$sig during a run" "$rc" /dev/null two
  rm -rf two; "$run" "$long" --out two >/dev/null 2>&1 & first=$!
  for _ in $(seq 100); do [ -f two/channels.csv.part ] && break; sleep 0.05; done
done
kill -KILL "$first"; wait "$first" 2>/dev/null
"$run" "$ok" --out two >stdout 2>stderr; rc=$?
report "run after a SIGKILLed run (stale lock, .part files)" "$rc" stderr two
echo "    left: $(ls -A two | tr '\n' ' ')"
sed 's#<record rate="200" channels="com.\* VAS_L.\* grf.\*"/>#<record rate="1000"/>#' "$ok" >every.xml
(ulimit -f 64; "$run" "$work/every.xml" --out fsize >stdout 2>stderr); rc=$?
report "file-size limit 64 KiB (as a full disk)" "$rc" stderr fsize
echo "    left: $(ls -A fsize | tr '\n' ' ')"
(ulimit -f 90; "$run" "$ok" --out fpng --snapshot 0 >stdout 2>stderr); rc=$?
report "file-size limit 90 KiB with a snapshot (PNG 100 kB, summary 82 kB)" "$rc" stderr fpng
echo "    left: $(ls -A fpng | tr '\n' ' '); snapshots listed: $(grep -o '"snapshots": \[[^]]*\]' fpng/summary.json 2>/dev/null | tr -d '\n ')"
