#!/usr/bin/env bash
# What the time step costs in a single contact: for fixed steps (fractions of the shortest contact
# time t_c) and the adaptive one, the restitution error of head-on impacts at the speeds a fill
# reaches (2 m/s, about a free fall through the 170 mm flask), for the smallest (3.58 mm) and the
# largest (10.1 mm) elements of #650, with the step they were resolved at as a fraction of their
# own shell contact time; the energy error of an elastic impact that reaches the hard cores
# (20 m/s); and the wall time and result of a coarse squeeze (examples/tiny-squeeze.yaml). The
# whole squeeze's accuracy against cost, against a reference and the seeds' noise, is
# docs/accuracy.md (examples/studies/accuracy.yaml). Writes bench/accuracy_cost.md.
# Usage: bench/accuracy_cost.sh [build dir]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rows=$work/rows.txt
: > "$rows"

impact() {  # run directory, class, relative speed (m/s), extra --set arguments...
  local dir=$1 class=$2 half
  half=$(python3 -c "print($3 / 2)")
  shift 3
  # Two elements of the class a hair apart on the x axis, meeting head-on.
  local x  # the radius (gsdem check's element table: class, count, diameter) and 10 micrometres
  x=$("$gsdem" check "$root/examples/two-sphere-impact.yaml" | awk -v c="$class" '$1 == c && NF == 8 {print $3 / 2 + 1e-5}')
  "$gsdem" run "$root/examples/two-sphere-impact.yaml" -o "$dir" --overwrite --quiet --threads 1 "$@" \
    --set "insertion.particles.0.class=$class" --set "insertion.particles.1.class=$class" \
    --set "insertion.particles.0.position=[-$x, 0, 0.08]" --set "insertion.particles.1.position=[$x, 0, 0.08]" \
    --set "insertion.particles.0.velocity=[$half, 0, 0]" --set "insertion.particles.1.velocity=[-$half, 0, 0]" > /dev/null
}

# KE after / KE before (history.csv), and the step taken over the pair's shell contact time
# (run.json: the mean step of the run, which for the adaptive step is the contact's own).
measure() {  # run directory, class
  python3 - "$1" "$2" <<'PY'
import csv, json, sys
d, c = sys.argv[1], int(sys.argv[2])
rows = list(csv.DictReader(open(d + "/history.csv")))
j = json.load(open(d + "/run.json"))
pair = [p for p in j["pair_contact_times"] if p["classes"] == [c, c]][0]
# The steps during the contact: the history rows with a contact, their dt.
touching = [float(r["dt_s"]) for r in rows if float(r["contacts"]) > 0]
dt = max(touching) if touching else j["dt_s"]
print(float(rows[-1]["kinetic_energy_J"]) / float(rows[0]["kinetic_energy_J"]), dt / pair["shell_contact_time_s"])
PY
}

settings=("fixed 0.2" "fixed 0.1" "fixed 0.05" "fixed 0.02" "fixed 0.01" "adaptive 0.2" "adaptive 0.1" "adaptive 0.05")
for scheme in symplectic_euler velocity_verlet; do
  for setting in "${settings[@]}"; do
    read -r kind f <<< "$setting"
    echo "$scheme, $kind dt = $f"
    adaptive=$([ "$kind" = adaptive ] && echo true || echo false)
    common=(--set time_step.integrator=$scheme --set time_step.fraction_of_contact_time=$f --set time_step.adaptive=$adaptive)
    impact "$work/small" 3 2 "${common[@]}"
    read -r ke_small res_small < <(measure "$work/small" 3)
    impact "$work/large" 0 2 "${common[@]}"
    read -r ke_large res_large < <(measure "$work/large" 0)
    impact "$work/el" 3 20 "${common[@]}" --set 'effects=[hcss]'
    read -r ke_el _ < <(measure "$work/el" 3)
    "$gsdem" run "$root/examples/tiny-squeeze.yaml" -o "$work/sq" --overwrite --quiet --threads 1 "${common[@]}" \
      --set output.particles=false --set output.walls=false > /dev/null
    read -r wall steps void < <(python3 -c "
import json; d = json.load(open('$work/sq/run.json')); print(d['wall_time_s'], d['steps'], d['final']['void_fraction'])")
    echo "$scheme $kind $f $ke_small $res_small $ke_large $res_large $ke_el $wall $steps $void" >> "$rows"
  done
done
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$rows" "$here/accuracy_cost.md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" <<'PY'
import math, sys, datetime
rows, out, commit, cpu = sys.argv[1:]
L = ["# The time step against a single contact", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, 1 thread",
     "- command: `bench/accuracy_cost.sh`",
     "- restitution: two #650 elements head-on at 2 m/s (a fill's impact speed; shells only), input e = 0.5,",
     "  measured as sqrt(KE after / KE before), for the smallest (3.58 mm, class 3: their core contact time is",
     "  t_c) and the largest (10.1 mm, class 0); beside each, the step during the contact over that pair's own",
     "  shell contact time (run.json's pair_contact_times). Elastic: two 3.58 mm elements at 20 m/s without",
     "  damping (the cores are reached), energy error |KE after / KE before - 1|. Squeeze: examples/tiny-squeeze.yaml,",
     "  whole run (one seed: its final void moves from one setting to the next as from one seed to the next).",
     "- adaptive: the fraction of the contact time of the stiffest slope in reach (docs/physics.md#the-adaptive-step).",
     "",
     "| integrator | time step | dt / own shell time, 3.58 mm | restitution error, 3.58 mm | dt / own shell time, 10.1 mm | restitution error, 10.1 mm | elastic energy error (cores) | squeeze wall s | steps | final void fraction |",
     "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
for line in open(rows):
    s, kind, f, kes, rs, kel, rl, kee, wall, steps, void = line.split()
    err = lambda ke: f"{abs(math.sqrt(float(ke)) - 0.5) / 0.5:.2%}"
    L.append(f"| {s} | {kind} {f} t_c | {float(rs):.3f} | {err(kes)} | {float(rl):.3f} | {err(kel)} | "
             f"{abs(float(kee) - 1):.2e} | {float(wall):.1f} | {steps} | {float(void):.4f} |")
open(out, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
