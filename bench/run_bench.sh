#!/usr/bin/env bash
# Speed benchmark: the #650 squeeze with 942 and 3181 elements, a fixed 0.1 s (50000
# steps at dt = 2e-6 s) of the dense squeeze phase, on 1 and 2 threads, side by side with the best
# peer (LAMMPS gran/hooke/history, bench/peers) on the same packing sizes, dt and skin, in the same
# run; plus the whole main job (examples/squeeze-650.yaml) on 2 threads.
# Writes bench/results.md (and results.json). Usage: bench/run_bench.sh [build dir]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=${1:-$root/build}
gsdem=$build/bin/gsdem
[ -x "$gsdem" ] || { echo "build gsdem first (cmake -S . -B build && cmake --build build)"; exit 1; }
if ! command -v lmp >/dev/null; then
  echo "installing the peer (Debian package lammps)"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get install -y -q --no-install-recommends lammps
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
json=$work/results.json
echo "[]" > "$json"

record() {  # name, case, threads, particle_steps_per_s, contacts_per_particle, peak_rss_kB, wall_s
  # The 1-minute load average at the end of the measurement: other work on this shared machine.
  python3 - "$json" "$@" "$(cut -d' ' -f1 /proc/loadavg)" <<'PY'
import json, sys
path, name, case, threads, rate, coord, rss, wall, load = sys.argv[1:]
rows = json.load(open(path))
rows.append({"code": name, "elements": int(case), "threads": int(threads), "particle_steps_per_s": float(rate),
             "contacts_per_particle": float(coord), "peak_rss_MB": float(rss) / 1024, "wall_s": float(wall),
             "load": float(load)})
json.dump(rows, open(path, "w"), indent=1)
PY
}

# Each code's figure is the best of $reps runs, gsdem and LAMMPS taking turns, so that a slow
# moment of this shared machine hits both alike; the median is kept beside it.
reps=${REPS:-3}
for n in 942 3181; do
  # gsdem's packing: one fill (bench/scenes/fill-N.yaml), which every timed squeeze starts from.
  echo "gsdem $n elements: the fill"
  "$gsdem" run "$here/scenes/fill-$n.yaml" -o "$root/out/bench/fill-$n" --overwrite --threads 2 --quiet > /dev/null
  # The peer: LAMMPS settles its own random packing (0.3 s), then the same 50000 squeeze steps.
  echo "LAMMPS $n elements: the fill"
  ( cd "$work" && cp "$here"/peers/* . && python3 gen_packing.py "$n" "init_$n.data" > /dev/null &&
    mpirun --allow-run-as-root -np 2 lmp -in in.settle -var case "$n" -log "log.settle_$n" > /dev/null )
  for rep in $(seq "$reps"); do
    for t in 1 2; do
      echo "gsdem $n elements, $t thread(s), run $rep of $reps"
      /usr/bin/time -f "%M" -o "$work/rss" "$gsdem" run "$here/scenes/squeeze-$n.yaml" -o "$work/g$n-$t" --overwrite --threads "$t" --quiet > /dev/null
      read -r rate coord wall < <(python3 -c "
import json; d = json.load(open('$work/g$n-$t/run.json'))
sq = [p for p in d['phases'] if p['type'] == 'squeeze'][0]
print(sq['particle_steps_per_s'], d['final']['mean_coordination'], sq['wall_s'])")
      record gsdem "$n" "$t" "$rate" "$coord" "$(cat "$work/rss")" "$wall"
      echo "LAMMPS $n elements, $t rank(s), run $rep of $reps"
      ( cd "$work" && /usr/bin/time -f "%M" -o "$work/rss" mpirun --allow-run-as-root -np "$t" -x OMP_NUM_THREADS=1 \
          lmp -in in.squeeze -var case "$n" -var model H -var modelfile "model_H_$n.in" -var tag "np$t" \
          -var nsteps 50000 -log "log.sq_${n}_np$t" > /dev/null )
      read -r rate coord wall < <(python3 -c "
import re; t = open('$work/log.sq_${n}_np$t').read()
m = re.search(r'Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms', t)
loop, steps, atoms = float(m.group(1)), int(m.group(3)), int(m.group(4))
c = re.findall(r'contacts/particle ([\d.]+)', t)
print(atoms * steps / loop, c[-1] if c else 'nan', loop)")
      record "LAMMPS gran/hooke/history" "$n" "$t" "$rate" "$coord" "$(cat "$work/rss")" "$wall"
    done
  done
done

echo "main job, 2 threads"
"$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/main" --overwrite --threads 2 --quiet > /dev/null
main_load=$(cut -d' ' -f1 /proc/loadavg)
main_wall=$(python3 -c "import json; print(json.load(open('$work/main/run.json'))['wall_time_s'])")
main_rate=$(python3 -c "import json; print(json.load(open('$work/main/run.json'))['particle_steps_per_s'])")

commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
cpu=$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)
cp "$json" "$here/results.json"
python3 - "$here/results.json" "$here/results.md" "$commit" "$cpu" "$(nproc)" "$main_wall" "$main_rate" "$main_load" <<'PY'
import json, sys, datetime
src, out, commit, cpu, cores, main_wall, main_rate, main_load = sys.argv[1:]
rows = json.load(open(src))
import statistics
def runs(code, n, t):
    return [r for r in rows if r["code"].startswith(code) and r["elements"] == n and r["threads"] == t]
def best(code, n, t):
    return max(runs(code, n, t), key=lambda r: r["particle_steps_per_s"])
def median(code, n, t):
    return statistics.median(r["particle_steps_per_s"] for r in runs(code, n, t))
L = ["# gsdem speed benchmark", "",
     f"- date: {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}",
     f"- machine: {cpu}, {cores} cores (shared with other work: compare the ratios, measured in the same run)",
     "- scene: #650 squeeze, Table 2 (942) and Table 4 (3181) elements, phi 50 x 170 mm flask, dt 2e-6 s, skin 0.5 mm;",
     "  timed stretch: 50000 steps of the squeeze at 0.05 m/s from the settled fill (bench/scenes/fill-N.yaml, then",
     "  squeeze-N.yaml). gsdem: Hard-Core/Soft-Shell, dash-pot, friction with history, cohesion, walls and plate.",
     "  LAMMPS: gran/hooke/history, its own settled packing of the same elements (bench/peers, from the team's",
     "  peer decks). Threads = OpenMP threads for gsdem, MPI ranks for LAMMPS.",
     f"- command: `bench/run_bench.sh` (REPS={len(runs('gsdem', 942, 1))}): each figure is the best of that many runs, the two",
     "  codes taking turns; the median beside it. load = the 1-minute load average after the best run (above",
     "  the thread count, other work shared the cores).", "",
     "| code | elements | threads | Mparticle-steps/s best | median | contacts/particle | peak RSS MB | timed s | load |",
     "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
for n in (942, 3181):
    for t in (1, 2):
        for code in ("gsdem", "LAMMPS"):
            r = best(code, n, t)
            L.append(f"| {r['code']} | {n} | {t} | {r['particle_steps_per_s']/1e6:.2f} | {median(code, n, t)/1e6:.2f} | "
                     f"{r['contacts_per_particle']:.2f} | {r['peak_rss_MB']:.0f} | {r['wall_s']:.2f} | {r['load']:.1f} |")
L += ["", "Ratios gsdem / LAMMPS, same run (best; median):", ""]
for n in (942, 3181):
    for t in (1, 2):
        L.append(f"- {n} elements, {t} thread(s)/rank(s): {best('gsdem', n, t)['particle_steps_per_s'] / best('LAMMPS', n, t)['particle_steps_per_s']:.2f}; "
                 f"{median('gsdem', n, t) / median('LAMMPS', n, t):.2f}")
# The packings differ (gsdem's cohesive bed has more contacts per element than the peer's):
# the work done per second, counted in contacts.
L += ["", "Per contact, gsdem / LAMMPS (particle-steps/s x contacts per particle, best runs):", ""]
for n in (942, 3181):
    for t in (1, 2):
        g, l = best('gsdem', n, t), best('LAMMPS', n, t)
        L.append(f"- {n} elements, {t} thread(s)/rank(s): {g['particle_steps_per_s'] * g['contacts_per_particle'] / (l['particle_steps_per_s'] * l['contacts_per_particle']):.2f}")
L += ["", f"Whole squeeze of #650 (examples/squeeze-650.yaml: fill + squeeze to 0.98 MPa + hold), 2 threads: "
      f"{float(main_wall):.1f} s wall, {float(main_rate)/1e6:.2f} Mparticle-steps/s overall (load {float(main_load):.1f}).", ""]
open(out, "w").write("\n".join(L))
print("\n".join(L))
PY
