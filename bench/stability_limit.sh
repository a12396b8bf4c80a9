#!/usr/bin/env bash
# The largest stable time step on the hardest beds, measured: the paper's squeeze of #650 (942
# elements, Table 2) and of silica (1017 elements, Table 5, sizes 4:1), filled, squeezed to
# 0.98 MPa and held, at time steps from 0.1 to 0.48 of the shortest contact time. A run is stable
# when it ends without a guard stopping it, its hold stays within 2 % of 0.98 MPa and its final void
# fraction is within 0.01 of the run at the default 0.05; the kinetic energy after the fill shows
# where the bed starts to gain energy. Writes bench/stability_limit.md. The solver refuses a dt above
# the limit measured here (kStableFractionOfContactTime in solver/step/simulation.hpp) unless
# time_step.limit is single_contact, as it is here.
#
#   bench/stability_limit.sh [build/bin/gsdem]
set -euo pipefail
cd "$(dirname "$0")/.."
gsdem=${1:-build/bin/gsdem}
out=out/stability_limit
mkdir -p "$out"
fractions="0.05 0.1 0.2 0.25 0.27 0.3 0.35 0.4 0.48"
result=bench/stability_limit.md
{
  echo "# Stability limit of the time step on dense beds"
  echo
  echo "\`bench/stability_limit.sh\`, $(date -u +%Y-%m-%d), $(nproc) cores ($(lscpu | sed -n 's/^Model name: *//p')), 2 threads."
  echo "dt as a fraction of the shortest contact time t_c (\`time_step.fraction_of_contact_time\`, with"
  echo "\`time_step.limit: single_contact\` so that the solver allows up to a single contact's limit, 0.49 t_c)."
  echo "Stable: finished, the hold within 2 % of 0.98 MPa, the final void fraction within 0.01 of the"
  echo "0.05 t_c run's, and the kinetic energy after the fill near that run's (a bed that gains energy"
  echo "from the integrator shows it here first). \"hold pressure range\": over the last half of the hold."
  echo "What the solver makes of it: docs/physics.md, Time step."
  echo
  echo "| scene | dt / t_c | status | final void | hold pressure range | max speed in hold (m/s) | max kinetic energy after the fill (J) | wall s |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
} > "$result"
for scene in squeeze-650 squeeze-silica-1017; do
  for f in $fractions; do
    dir="$out/$scene-$f"
    start=$(date +%s.%N)
    set +e
    "$gsdem" run "examples/$scene.yaml" -o "$dir" --overwrite --threads 2 --quiet \
      --set time_step.fraction_of_contact_time="$f" --set time_step.adaptive=false --set time_step.limit=single_contact \
      --set phases.2.max_time_s=0.05 > /dev/null 2> "$dir.err"
    set -e
    wall=$(python3 -c "print($(date +%s.%N) - $start)")
    python3 - "$dir" "$scene" "$f" "$wall" >> "$result" <<'EOF'
import csv, json, sys
d, scene, f, wall = sys.argv[1:]
info = json.load(open(d + "/run.json"))
rows = [r for r in csv.DictReader(open(d + "/history.csv")) if r["phase"] == "hold"]
tail = rows[len(rows) // 2:]
if tail:
    p = [float(r["plate_pressure_Pa"]) for r in tail]
    rng = "%+.1f %% .. %+.1f %%" % (100 * (min(p) / 0.98e6 - 1), 100 * (max(p) / 0.98e6 - 1))
    vmax = "%.3g" % max(float(r["max_speed_m_per_s"]) for r in rows)
else:
    rng, vmax = "-", "-"
energy = max((float(r["kinetic_energy_J"]) for r in csv.DictReader(open(d + "/history.csv")) if r["phase"] != "fill"), default=0)
error = info.get("error", "")
why = "too fast for the step" if "cannot resolve" in error else "cores through each other" if "cores pass" in error else error[:60]
status = "finished" if info["status"] == "finished" else "stopped at t = %.3f s: %s" % (info["final"]["time_s"], why)
print("| %s | %s | %s | %.4f | %s | %s | %.3g | %.0f |" % (scene, f, status, info["final"]["void_fraction"], rng, vmax, energy, float(wall)))
EOF
  done
done
echo "wrote $result"
