#!/usr/bin/env bash
# The ParaView side at 10^6 elements, on a real solver run: bench/scale.sh's widest flask (the
# paper's elements, 10^6 of them, in a flask of radius 25 mm x sqrt(10^6 / 942)), 2 ms of its fill.
#  1. the run alone (snapshots every 1 ms: three, the last with the fill's layers);
#  2. the same with the Catalyst extract script (pipelines/catalyst/extract_vtp.py) every 40 steps
#     and no VTP output of the solver's own;
#  3. the same with the Fig. 8 render script (pipelines/catalyst/render_layers.py) every 40 steps;
#  4. pvpython with the GreenSand plugin on run 1's directory (bench/plugin/million.py): the run
#     reader, the filters and the first look, each timed, with the memory.
# The Catalyst figures are the adaptor's own clock (GSDEM_CATALYST_TIMING=1) per step with data;
# memory is the peak resident size of each process (/usr/bin/time). Two threads.
# Writes bench/plugin/million.md and docs/images/million_first_look.png.
# Usage: bench/plugin/million.sh [build dir]   (about 5 minutes)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
gsdem=$build/bin/gsdem
plugin=$build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so
[ -x "$gsdem" ] && [ -f "$plugin" ] || { echo "build gsdem with the plugin first (scripts/setup.sh, cmake --build build)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/../widened_flask.sh"
n=1000000
widened_flask "$n"
common=(--threads 2 --quiet --overwrite "${widened[@]}" --set "phases=[{type: fill, min_time_s: 0.002, max_time_s: 0.002}]"
        --set output.every_s=0.001 --set output.history_every_s=0.0005 --set output.checkpoint_every_s=0)
scene=$root/examples/squeeze-650.yaml
xvfb=$root/tests/plugin/with_xvfb.sh

echo "1. the run alone"
/usr/bin/time -f "%M" -o "$work/run.rss" "$gsdem" run "$scene" -o "$work/run" "${common[@]}" > /dev/null
echo "2. with the Catalyst extracts"
no_vtp=(--set output.particles=false --set output.walls=false --set output.catalyst_every_steps=10)
GSDEM_CATALYST_TIMING=1 GSDEM_CATALYST_EVERY=40 GSDEM_CATALYST_OUTPUT="$work/extracts" \
  /usr/bin/time -f "%M" -o "$work/extract.rss" "$gsdem" run "$scene" -o "$work/extract" "${common[@]}" "${no_vtp[@]}" \
  --catalyst "$root/pipelines/catalyst/extract_vtp.py" > /dev/null 2> "$work/extract.err"
echo "3. with the Catalyst render"
GSDEM_CATALYST_TIMING=1 GSDEM_CATALYST_EVERY=40 GSDEM_CATALYST_OUTPUT="$work/renders" GSDEM_CATALYST_SIZE="800 1000" \
  "$xvfb" 140 /usr/bin/time -f "%M" -o "$work/render.rss" "$gsdem" run "$scene" -o "$work/render" "${common[@]}" \
  "${no_vtp[@]}" --catalyst "$root/pipelines/catalyst/render_layers.py" > /dev/null 2> "$work/render.err"
echo "4. pvpython with the plugin"
"$xvfb" 150 /usr/bin/time -f "%M" -o "$work/pvpython.rss" pvpython --force-offscreen-rendering "$here/million.py" "$plugin" \
  "$work/run" "$root/docs/images/million_first_look.png" > "$work/pvpython.json" 2> "$work/pvpython.err" ||
  { cat "$work/pvpython.err"; exit 1; }

commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
cpu=$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)
python3 - "$work" "$here/million.md" "$commit" "$cpu" "$(tail -n 1 "$work/pvpython.json")" <<'PY'
import datetime, glob, json, os, re, sys
work, md, commit, cpu, pv = sys.argv[1:]
pv = json.loads(pv)
rss = {k: int(open(os.path.join(work, k + ".rss")).read().split()[-1]) / 1024 for k in ("run", "extract", "render", "pvpython")}
run = json.load(open(os.path.join(work, "run", "run.json")))
fill = run["phases"][0]


def timing(name):
    text = open(os.path.join(work, name + ".err")).read()
    m = re.search(r"steps with data (\d+), [\d.]+ s, ([\d.]+) ms per step \(building the channels ([\d.]+) ms, "
                  r"the scripts' CoProcess ([\d.]+) ms\)", text)
    if not m:
        sys.exit("no Catalyst timing in %s.err:\n%s" % (name, text[-2000:]))
    return int(m.group(1)), float(m.group(2)), float(m.group(3)), float(m.group(4))


extract, render = timing("extract"), timing("render")
extract_bytes = sum(os.path.getsize(f) for f in glob.glob(os.path.join(work, "extracts", "particles_*.vtp")))
extracts = len(glob.glob(os.path.join(work, "extracts", "particles_*.vtp")))
snapshot = os.path.getsize(os.path.join(work, "run", "particles", "particles_000001.vtp"))
step_ms = 1e3 * fill["wall_s"] / fill["steps"]
L = ["# The ParaView side at 10^6 elements", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, 2 threads",
     f"- command: `bench/plugin/million.sh`: examples/squeeze-650.yaml with {run['element_count']} elements (the paper's",
     f"  sizes) in a flask of radius {run['flask']['radius_m'] * 1e3:.0f} mm, the first 2 ms of the fill "
     f"({fill['steps']} steps, {step_ms:.0f} ms each);",
     "  snapshots every 1 ms; Catalyst scripts every 40 steps (the adaptor's own clock per step with data);",
     "  pvpython with the GreenSand plugin on the run's last snapshot (the fill's end, with its layers)", "",
     "| what | time | peak resident memory |", "| --- | --- | --- |",
     f"| the run alone (solver, {run['element_count']} elements) | {run['wall_time_s']:.1f} s | {rss['run']:.0f} MB |",
     f"| Catalyst extract (particles and walls VTP, {extract_bytes / max(extracts, 1) / 1e6:.0f} MB each, uncompressed; "
     f"the solver's own snapshot: {snapshot / 1e6:.0f} MB, zlib) | {extract[1]:.0f} ms per extract (channels {extract[2]:.0f} ms, "
     f"script {extract[3]:.0f} ms), {extract[1] / step_ms:.1f} steps' time | {rss['extract']:.0f} MB |",
     f"| Catalyst render (Fig. 8, cut open, 800 x 1000 PNG, llvmpipe) | {render[1] / 1e3:.1f} s per image "
     f"(channels {render[2]:.0f} ms, script {render[3] / 1e3:.1f} s), {render[1] / step_ms:.0f} steps' time | {rss['render']:.0f} MB |"]
for r in pv["rows"]:
    L.append(f"| pvpython: {r['step']} | {r['s']:.2f} s | {r['rss_MB']:.0f} MB (then) |")
L.append(f"| pvpython: the whole process | | {rss['pvpython']:.0f} MB |")
L += ["", f"The plugin read {pv['elements']} points at t = {pv['time_s']:.4f} s ({pv['outputs']} outputs). "
      "The first look's image: docs/images/million_first_look.png."]
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
