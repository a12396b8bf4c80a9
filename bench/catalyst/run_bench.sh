#!/usr/bin/env bash
# Cost of in-situ processing: the 3181-element #650 squeeze of bench/scenes (the dense
# squeeze from the settled fill, bench/scenes/fill-3181.yaml, run first if out/bench has none), a
# fixed stretch of STEPS steps, run
#   base     without Catalyst (no particle output)
#   nothing  with a script that asks for nothing (tests/catalyst/scripts/asks_nothing.py)
#   csv      the in-situ CSV every 100 steps (pipelines/catalyst/history_csv.py)
#   extract  VTP extracts (particles + walls) every 100 steps (pipelines/catalyst/extract_vtp.py)
#   extract_vtk  the same with VTK's XML writer (bench/catalyst/extract_vtk_writer.py)
#   extract_floor  the same files' bytes written from memory (bench/catalyst/extract_floor.py):
#            the least an extract can cost here
#   render   the Fig. 8 render every 1000 steps (pipelines/catalyst/render_layers.py, xvfb-run)
#   vtp      no Catalyst, the solver's own VTP writer every step (particles + walls), over the
#            first VTP_STEPS steps only (it writes a file pair per step), compared per step
# each REPEATS times, interleaved, on each of THREADS; the fastest repeat counts (the machine is
# shared). The scripts are asked every output.catalyst_every_steps steps (default 10). Times: the
# adaptor's own clock (GSDEM_CATALYST_TIMING=1), the time loop (the phase's wall_s in run.json) and
# the whole process (with Catalyst's start-up: Python, ParaView, the first import).
# Writes bench/catalyst/results.md and results.json.
#
#   bench/catalyst/run_bench.sh [build dir]  (env: STEPS=5000 VTP_STEPS=1000 REPEATS=3 THREADS="1 2")
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
gsdem=$build/bin/gsdem
[ -x "$gsdem" ] || { echo "build gsdem first"; exit 1; }
STEPS=${STEPS:-5000}
REPEATS=${REPEATS:-3}
THREADS=${THREADS:-"1 2"}
scene=$root/bench/scenes/squeeze-3181.yaml
dt=2e-6  # the bench scene's time step
VTP_STEPS=${VTP_STEPS:-1000}
stretch=$(python3 -c "print($STEPS * $dt)")
vtp_stretch=$(python3 -c "print($VTP_STEPS * $dt)")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ -f "$root/out/bench/fill-3181/particles.pvd" ] ||
  "$gsdem" run "$root/bench/scenes/fill-3181.yaml" -o "$root/out/bench/fill-3181" --overwrite --threads 2 --quiet > /dev/null
# The stretch: the first STEPS steps of the squeeze.
common=(--quiet --set "phases.0.max_time_s=$stretch")
rows=$work/rows.txt
: > "$rows"

run_case() {  # name threads [args...]
  local name=$1 t=$2
  shift 2
  local out=$work/$name-$t
  rm -rf "$out"
  local t0 t1
  t0=$(date +%s.%N)
  GSDEM_CATALYST_TIMING=1 "$@" "$gsdem" run "$scene" -o "$out" --overwrite --threads "$t" "${common[@]}" "${ARGS[@]}" > "$out.log" 2>&1 ||
    { cat "$out.log"; exit 1; }
  t1=$(date +%s.%N)
  python3 - "$out/run.json" "$name" "$t" "$t0" "$t1" "$out.log" >> "$rows" <<'PY'
import json, re, sys
path, name, t, t0, t1, log = sys.argv[1:]
d = json.load(open(path))
loop = sum(p["wall_s"] for p in d["phases"])
# The adaptor's own clock (GSDEM_CATALYST_TIMING=1): seconds on idle steps and on steps with data.
m = re.search(r"idle steps (\d+), ([0-9.e+-]+) s, .*steps with data (\d+), ([0-9.e+-]+) s, .*"
              r"building the channels ([0-9.e+-]+) ms, the scripts' CoProcess ([0-9.e+-]+) ms", open(log).read())
idle_n, idle_s, busy_n, busy_s, build_ms, script_ms = (m.groups() if m else (0, 0, 0, 0, 0, 0))
print(name, t, d["steps"], loop, float(t1) - float(t0), idle_n, idle_s, busy_n, busy_s, build_ms, script_ms)
PY
  rm -rf "$out"
}

for t in $THREADS; do
  for r in $(seq "$REPEATS"); do
    echo "threads $t, repeat $r"
    ARGS=(); run_case base "$t" env
    ARGS=(--catalyst "$root/tests/catalyst/scripts/asks_nothing.py"); run_case nothing "$t" env
    ARGS=(--catalyst "$root/pipelines/catalyst/history_csv.py"); run_case csv "$t" env GSDEM_CATALYST_EVERY=100
    ARGS=(--catalyst "$root/pipelines/catalyst/extract_vtp.py"); run_case extract "$t" env GSDEM_CATALYST_EVERY=100
    ARGS=(--catalyst "$here/extract_vtk_writer.py"); run_case extract_vtk "$t" env GSDEM_CATALYST_EVERY=100
    ARGS=(--catalyst "$here/extract_floor.py"); run_case extract_floor "$t" env GSDEM_CATALYST_EVERY=100
    ARGS=(--catalyst "$root/pipelines/catalyst/render_layers.py")
    run_case render "$t" env GSDEM_CATALYST_EVERY=1000 xvfb-run -a -n 181 -s "-screen 0 1280x1024x24 -noreset"
    # (fewer steps: each writes 3181 particles; compared per step)
    ARGS=(--set output.particles=true --set output.walls=true --set "output.every_s=$dt"
          --set "phases.0.max_time_s=$vtp_stretch")
    run_case vtp "$t" env
  done
done

commit=$(git -C "$root" rev-parse --short HEAD)
cpu=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
python3 - "$rows" "$here/results.md" "$here/results.json" "$commit" "$cpu" "$(nproc)" "$STEPS" "$REPEATS" \
  "$(uptime | sed 's/.*load average: //')" <<'PY'
import json, sys
rows_path, md, js, commit, cpu, ncpu, steps, repeats, load = sys.argv[1:]
best = {}
# The solver's own step at each thread count: the fastest (time loop - adaptor time) / steps of all
# runs (the base run alone is one sample of a noisy machine; each run gives one).
solver_step = {}
for line in open(rows_path):
    name, t, n, loop, wall, idle_n, idle_s, busy_n, busy_s, build_ms, script_ms = line.split()
    if name != "vtp":
        step = (float(loop) - float(idle_s) - float(busy_s)) / int(n)
        solver_step[int(t)] = min(solver_step.get(int(t), 1e9), step)
    key = (name, int(t))
    cur = best.get(key)
    if cur is None or float(loop) < cur["loop_s"]:
        best[key] = {"case": name, "threads": int(t), "steps": int(n), "loop_s": float(loop),
                     "process_s": float(wall), "idle_us": 1e9, "busy_ms": 1e9, "busy_n": int(busy_n),
                     "idle_n": int(idle_n), "build_ms": 1e9, "script_ms": 1e9}
    r = best[key]
    r["process_s"] = min(r["process_s"], float(wall))
    if int(idle_n):
        r["idle_us"] = min(r["idle_us"], 1e6 * float(idle_s) / int(idle_n))
    if int(busy_n):
        r["busy_ms"] = min(r["busy_ms"], 1e3 * float(busy_s) / int(busy_n))
        r["build_ms"] = min(r["build_ms"], float(build_ms))
        r["script_ms"] = min(r["script_ms"], float(script_ms))
json.dump({"stretch": sorted(best.values(), key=lambda r: (r["threads"], r["case"])),
           "solver_step_us": {str(t): 1e6 * v for t, v in solver_step.items()}}, open(js, "w"), indent=1)
label = {
    "base": "no Catalyst",
    "nothing": "(a) Catalyst, script asks for nothing",
    "csv": "(b) in-situ CSV every 100 steps",
    "extract": "(b) VTP extracts every 100 steps",
    "extract_vtk": "(b) the same extracts through VTK's XML writer",
    "extract_floor": "(b) the same extracts' bytes from memory (the floor)",
    "render": "(c) Fig. 8 render every 1000 steps",
    "vtp": "solver VTP output every step, no Catalyst (wall clock vs no Catalyst)",
}
out = ["# Catalyst cost benchmark", "",
       "Written by `bench/catalyst/run_bench.sh` (do not edit by hand).", "",
       "- commit %s; %s, %s cores (shared with other work; load average at the end: %s)" % (commit, cpu, ncpu, load),
       "- scene: `bench/scenes/squeeze-3181.yaml` (#650, 3181 elements, dt 2e-6 s), the first %s steps of "
       "the squeeze from the settled fill (dense bed, about 4.7 contacts per element); the scripts are asked "
       "every 10 steps (output.catalyst_every_steps, the default)" % steps,
       "- fastest of %s interleaved repeats; loop = the time loop (sum of the phases' wall time in "
       "run.json), process = the whole program (adds Catalyst's start-up: Python, ParaView, first import)" % repeats,
       ""]
for t in sorted({k[1] for k in best}):
    base_per = solver_step[t]
    out += ["## %d thread%s" % (t, "s" if t > 1 else ""), "",
            "In the adaptor (its own clock, fastest repeat): a step the scripts were asked about and",
            "none wanted (idle), a step with data, and the mean over all steps relative to the solver's",
            "step, %.1f us: the fastest (time loop - adaptor time) / steps of all runs at this thread" % (1e6 * base_per),
            "count. This is the reliable figure; the wall-clock columns after it carry the noise of the",
            "shared machine. A step with data splits into ParaView's RequestDataDescription (the",
            "rest), building the channels and the scripts' CoProcess.",
            "",
            "| case | idle step us | step with data ms | of it: build, CoProcess ms | adaptor us per step | overhead | loop s | per step us | process s |",
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for name in ("base", "nothing", "csv", "extract", "extract_vtk", "extract_floor", "render", "vtp"):
        r = best.get((name, t))
        if not r:
            continue
        per = r["loop_s"] / r["steps"]
        if name in ("base", "vtp"):
            extra = per - base_per if name == "vtp" else 0.0
            idle = busy = split = "-"
        else:
            idle_us = 0.0 if r["idle_us"] >= 1e9 else r["idle_us"]
            busy_ms = 0.0 if r["busy_ms"] >= 1e9 else r["busy_ms"]
            extra = (idle_us * 1e-6 * r["idle_n"] + busy_ms * 1e-3 * r["busy_n"]) / r["steps"]
            idle, busy = "%.2f" % idle_us, ("%.2f" % busy_ms if r["busy_n"] else "-")
            split = "%.2f, %.2f" % (r["build_ms"], r["script_ms"]) if r["busy_n"] else "-"
        over = "-" if name == "base" else "%+.2f %%" % (100 * extra / base_per)
        out.append("| %s | %s | %s | %s | %s | %s | %.3f | %.1f | %.2f |" % (
            label[name], idle, busy, split, "-" if name == "base" else "%.2f" % (1e6 * extra), over,
            r["loop_s"], 1e6 * per, r["process_s"]))
    out.append("")
open(md, "w").write("\n".join(out))
print("\n".join(out))
PY
