#!/usr/bin/env bash
# Remakes the figures and tables under docs/ that a command makes, from the scenes up, in groups:
#
#   run       examples/squeeze-650.yaml: docs/images/layers.png, first_look.png, compaction_chart.png,
#             void_profile.png                                                    (about 1 minute)
#   molds     examples/pattern-step.yaml and pattern-pocket.yaml: their hardness maps and the table
#             of docs/molds.md "Where the mold is soft"                           (about 3 minutes)
#   estimate  bench/estimate.sh: what gsdem check expects against the runs
#             (bench/estimate.md, docs/performance.md "What check expects")       (about 6 minutes)
#   calibration  the cohesion of every scene of the paper's studies, into docs/calibration/ and the
#             examples (scripts/calibrate_scenes.sh); before the groups below  (about 10 minutes)
#   studies   the paper's Fig. 5-8 and docs/studies/ (pipelines/figures/all_figures.sh)  (about 20 minutes)
#   fig7      what decides how straight Fig. 7's curves are: the rearrangement measured in the
#             squeezes (pipelines/figures/rearrangement.py) and the sensitivity studies
#             (examples/studies/fig7-sensitivity*.yaml), docs/studies/ and docs/images/fig7_*.png
#                                                                              (about 35 minutes)
#   accuracy  examples/studies/accuracy.yaml: docs/images/accuracy_pareto.png and
#             docs/studies/accuracy/                                               (about 20 minutes)
#   million   bench/plugin/million.sh: a million elements opened in ParaView,
#             docs/images/million_first_look.png                                   (about 2 minutes)
#
# Resumable: a run is kept (under OUT, default out/docs) while the solver's sources and its example
# are those it was made with, and the studies continue where they stopped. docs/images/README.md
# records, for each image, the group that made it and the commit it came from.
# Usage: scripts/make_docs_figures.sh [--build DIR] [--out DIR] [GROUP...]   (default: run molds)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build out=$root/out/docs groups=()
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    run|molds|estimate|calibration|studies|fig7|accuracy|million) groups+=("$1"); shift ;;
    *) echo "make_docs_figures: unknown group or option '$1' (run, molds, estimate, calibration, studies, fig7, accuracy, million)" >&2; exit 2 ;;
  esac
done
[ ${#groups[@]} -gt 0 ] || groups=(run molds)
gsdem=$build/bin/gsdem
plugin=$build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so
[ -x "$gsdem" ] && [ -f "$plugin" ] || { echo "make_docs_figures: build gsdem and its plugin first (cmake --build $build)" >&2; exit 1; }
images=$root/docs/images
commit=$(git -C "$root" rev-parse --short HEAD)
dirty=$(git -C "$root" status --porcelain -- solver catalyst pvplugins pipelines | head -n 1)
[ -z "$dirty" ] || commit="$commit+changes"
solver_tree=$(git -C "$root" rev-parse HEAD:solver)
python=${PYTHON:-/usr/bin/python3}  # Debian's, with numpy and matplotlib (setup.sh), whatever python3 is first on the PATH
pvpython_with_plugin() { "$root/tests/plugin/with_xvfb.sh" 180 pvpython "$@" --plugin "$plugin"; }

# A run of an example under OUT, again only if it is unfinished or the solver or the example
# changed since.
run_example() {  # name
  local dir=$out/$1 made_by
  made_by="$solver_tree $(git -C "$root" hash-object "$root/examples/$1.yaml")"
  if [ -f "$dir/run.json" ] && [ "$(cat "$dir/made_by" 2>/dev/null)" = "$made_by" ] &&
     python3 -c "import json, sys; sys.exit(json.load(open('$dir/run.json'))['status'] != 'finished')"; then
    echo "make_docs_figures: $1: the run of this solver is there"
    return
  fi
  echo "make_docs_figures: $1: running (gsdem run examples/$1.yaml, 2 threads)"
  "$gsdem" run "$root/examples/$1.yaml" -o "$dir" --overwrite --threads 2 --quiet
  echo "$made_by" > "$dir/made_by"
}

# docs/images/README.md: one row per image, the group and commit that made it.
made() {  # group image...
  local group=$1
  shift
  python3 - "$images/README.md" "$group" "$commit" "$@" <<'PY'
import datetime, os, re, sys
path, group, commit, made = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
rows = {}
if os.path.exists(path):
    for line in open(path):
        m = re.match(r"\| `([^`]+)` \|", line)
        if m:
            rows[m.group(1)] = line.rstrip("\n")
day = datetime.datetime.utcnow().strftime("%Y-%m-%d")
for image in made:
    rows[image] = f"| `{image}` | `scripts/make_docs_figures.sh {group}` | {commit} | {day} |"
with open(path, "w") as f:
    f.write("# The figures of docs/\n\nEach image here is made by `scripts/make_docs_figures.sh GROUP` "
            "(see its head for the groups), from the commit named.\n\n"
            "| image | made by | commit | date |\n| --- | --- | --- | --- |\n")
    for image in sorted(rows):
        f.write(rows[image] + "\n")
PY
}

group_run() {
  run_example squeeze-650
  local r=$out/squeeze-650/run.json
  pvpython_with_plugin "$root/pipelines/render_layers.py" "$r" "$images/layers.png" --size 1000 700
  pvpython_with_plugin "$root/pipelines/figures/first_look.py" "$r" "$images/first_look.png"
  pvpython_with_plugin "$root/pipelines/compaction_chart.py" "$r" "$images/compaction_chart.png"
  pvpython_with_plugin "$root/pipelines/void_profile.py" "$r" "$out/squeeze-650-profile.csv" --png "$images/void_profile.png"
  made run layers.png first_look.png compaction_chart.png void_profile.png
}

group_molds() {
  local name
  for name in step pocket; do
    run_example "pattern-$name"
    pvpython_with_plugin "$root/pipelines/mold_hardness.py" "$out/pattern-$name/run.json" "$images/pattern_${name}_hardness.png" \
      --csv "$out/pattern-$name-cells.csv"
  done
  # The table between its two marks in docs/molds.md (numpy: pvpython's).
  pvpython "$root/pipelines/figures/mold_faces.py" "$out/pattern-step-cells.csv" "$out/pattern-pocket-cells.csv" \
    > "$out/mold_faces.md"
  python3 - "$root/docs/molds.md" "$commit" "$out" <<'PY'
import json, sys
md, commit, out = sys.argv[1:]
void = [json.load(open(f"{out}/pattern-{n}/run.json"))["final"]["void_fraction"] for n in ("step", "pocket")]
table = open(f"{out}/mold_faces.md").read()
block = (f"At the end of the hold at 0.98 MPa, seed 1, commit {commit} (the flask's global void fraction "
         f"{void[0]:.2f} for the step, {void[1]:.2f} for the pocket: a solid fraction of {1 - void[0]:.2f} and "
         f"{1 - void[1]:.2f} in the bulk):\n\n{table}")
start, end = "<!-- faces: scripts/make_docs_figures.sh molds -->\n", "<!-- /faces -->\n"
text = open(md).read()
head, rest = text.split(start)
open(md, "w").write(head + start + block + end + rest.split(end, 1)[1])
print(block)
PY
  made molds pattern_step_hardness.png pattern_pocket_hardness.png
}

group_estimate() { "$root/bench/estimate.sh" "$build"; }

group_calibration() { "$root/scripts/calibrate_scenes.sh" "$build"; }

group_studies() {
  "$root/pipelines/figures/all_figures.sh" "$build" "$out/studies"
  made studies fig5_element_counts.png fig6_sands.png fig7_linearity.png fig8_layers.png
}

group_fig7() {
  local figures=$root/pipelines/figures
  PYTHONPATH="$build/python" "$python" "$figures/rearrangement.py" run "$out/rearrangement"
  mkdir -p "$root/docs/studies/rearrangement"
  "$python" "$figures/rearrangement.py" plot "$out/rearrangement" "$images/fig7_rearrangement.png" \
    --table "$root/docs/studies/rearrangement/summary.csv"
  for s in fig7-sensitivity fig7-sensitivity-950; do
    "$gsdem" study "$root/examples/studies/$s.yaml" -o "$out/studies/$s" || echo "make_docs_figures: $s: some runs failed"
    mkdir -p "$root/docs/studies/$s"
    cp "$out/studies/$s"/{groups.csv,runs.csv} "$root/docs/studies/$s/"
    "$python" "$figures/fig7_sensitivity.py" "$out/studies/$s" "$images/${s//-/_}.png" \
      --csv "$root/docs/studies/$s/sensitivity.csv"
  done
  made fig7 fig7_rearrangement.png fig7_sensitivity.png fig7_sensitivity_950.png
}

group_accuracy() {
  "$gsdem" study "$root/examples/studies/accuracy.yaml" -o "$out/studies/accuracy" --jobs 2 ||
    echo "make_docs_figures: accuracy: some runs failed"
  mkdir -p "$root/docs/studies/accuracy"
  "$python" "$root/pipelines/figures/accuracy_pareto.py" "$out/studies/accuracy" "$images/accuracy_pareto.png" \
    --table "$root/docs/studies/accuracy/table.md"
  made accuracy accuracy_pareto.png
}

group_million() {
  "$root/bench/plugin/million.sh" "$build"
  made million million_first_look.png
}

for g in "${groups[@]}"; do
  echo "make_docs_figures: $g"
  "group_$g"
done
echo "make_docs_figures: done (${groups[*]}), commit $commit; docs/images/README.md lists what made each image"
