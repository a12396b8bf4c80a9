#!/usr/bin/env bash
# Which of a step's passes cost more per element once the bed leaves the caches: the falling fill
# (bench/scale.sh's widened flask, its first 1 ms) at 10^4 and at 10^6 elements on one thread
# pinned to a core, perf's cpu-clock samples per function (Debian's linux-perf) turned into ns per
# element-step and grouped by pass. The 10^4 run is repeated REPEAT times (default 20) to gather
# as many samples as the one 10^6 run. Writes bench/pass_scale.md.
# Usage: [REPEAT=20] bench/pass_scale.sh [build dir]   (under a minute)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
repeat=${REPEAT:-20}
command -v perf > /dev/null || { echo "pass_scale: perf not found (Debian's linux-perf)"; exit 1; }
command -v taskset > /dev/null || { echo "pass_scale: taskset not found (util-linux)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/widened_flask.sh"

fill() {  # N OUT: the first 1 ms of the fill of N elements, one thread on core 1
  widened_flask "$1"
  taskset -c 1 "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$2" --overwrite --threads 1 --quiet "${widened[@]}" \
    --set "phases=[{type: fill, min_time_s: 0.001, max_time_s: 0.001}]" \
    --set output.particles=false --set output.walls=false --set output.checkpoint_every_s=0 > /dev/null
}
export -f fill widened_flask
export gsdem root
for n in 10000 1000000; do
  runs=1
  [ "$n" = 10000 ] && runs=$repeat
  echo "$n elements, $runs run(s) of the fill's first 1 ms, 1 thread"
  perf record -q -F 2000 -o "$work/$n.data" -- bash -c "for r in \$(seq $runs); do fill $n $work/run$n; done" \
    > /dev/null 2>&1
  perf report -q -i "$work/$n.data" --stdio --no-children --sort symbol -F period,symbol -t '|' 2> /dev/null \
    > "$work/$n.txt"
  echo "$runs" > "$work/$n.runs"
done

commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work" "$here/pass_scale.md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" <<'PY'
import collections, datetime, json, os, re, sys
work, md, commit, cpu = sys.argv[1:]
# The step's passes by the functions that make them. The rest of the samples (clearing and copying
# arrays, the system's interrupts, OpenMP) mix the steps' with the set-up's: left out. The list's
# first build is the set-up's too, but shares its functions with the steps' builds: counted with them.
passes = [("the force kernel (pairs, walls)", r"compute_forces"),
          ("the neighbour list's builds (sort, re-order, list)",
           r"NeighbourList::(list_pairs|renumber|build)|permute|spatial_order|merge|WallCandidates"),
          ("the kick (velocities, spins)", r"Integrator::kick"),
          ("the drift (positions)", r"Integrator::drift"),
          ("the skin test", r"needs_rebuild")]
rows, per_step, builds = {}, {}, {}
for n in ("10000", "1000000"):
    runs = int(open(os.path.join(work, n + ".runs")).read())
    run = json.load(open(os.path.join(work, "run" + n, "run.json")))
    phase = run["phases"][-1]
    element_steps = runs * phase["steps"] * int(n)
    per_step[n] = phase["wall_s"] / phase["steps"] / int(n) * 1e9
    builds[n] = (run["neighbour_list_builds"], phase["steps"])
    sums = collections.Counter()
    for line in open(os.path.join(work, n + ".txt")):
        parts = line.strip().split("|")
        if len(parts) < 2 or not parts[0].strip().isdigit():
            continue
        symbol = re.sub(r"^\[.\]\s*", "", parts[1].strip())
        name = next((p for p, rx in passes if re.search(rx, symbol)), None)
        if name:
            sums[name] += int(parts[0])
    rows[n] = {k: v / element_steps for k, v in sums.items()}  # ns of samples per element-step
L = ["# A step's passes at 10^4 and 10^6 elements, per core", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, 1 thread pinned to a core",
     "- command: `bench/pass_scale.sh` (the falling fill's first 1 ms in bench/scale.sh's widened flask; perf's",
     "  cpu-clock samples of the step's functions, in ns per element-step of the fill; the 10^4 fill run "
     f"{open(os.path.join(work, '10000.runs')).read().strip()} times;",
     "  the samples of clearing and copying arrays, the system and OpenMP are left out, as they mix with the",
     "  set-up's; the list's builds include the set-up's first one, which sorts the elements out of their",
     "  insertion order, so that row is an upper bound for the steps' builds)",
     f"- measured (run.json): {per_step['10000']:.1f} ns per element-step at 10^4, {per_step['1000000']:.1f} at 10^6, "
     f"{per_step['1000000'] / per_step['10000']:.2f} times; list builds {builds['10000'][0]} and {builds['1000000'][0]} "
     f"in {builds['10000'][1]} and {builds['1000000'][1]} steps", "",
     "| pass | ns per element-step at 10^4 | at 10^6 | 10^6 / 10^4 |", "| --- | --- | --- | --- |"]
for name, _ in passes:
    a, b = rows["10000"].get(name, 0.0), rows["1000000"].get(name, 0.0)
    L.append(f"| {name} | {a:.1f} | {b:.1f} | {b / a:.2f} |" if a > 0 else f"| {name} | {a:.1f} | {b:.1f} | |")
a, b = (sum(rows[k].values()) for k in ("10000", "1000000"))
L.append(f"| these passes together | {a:.1f} | {b:.1f} | {b / a:.2f} |")
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
