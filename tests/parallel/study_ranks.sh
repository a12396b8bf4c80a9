#!/usr/bin/env bash
# A study whose runs step on 2 ranks each (ranks_per_run: 2): `gsdem study` starts each run as
# mpirun -np 2 gsdem run, the runs finish with run.json's ranks, `plan` prints the mpirun lines, and
# a second `gsdem study` finds them finished.
# Usage: study_ranks.sh GSDEM SCENE WORK_DIR   (mpirun on PATH; as root, OMPI_ALLOW_RUN_AS_ROOT set)
set -euo pipefail
gsdem=$1 scene=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cat > "$work/ranks.yaml" <<YAML
name: ranks
scene: $scene
set: {phases.0.max_time_s: 0.05, phases.1.max_time_s: 0.02, phases.2.max_time_s: 0.005, output.every_s: 0.01}
sweep: {seed: [1, 2]}
threads_per_run: 1
ranks_per_run: 2
output: {directory: $work/study}
YAML
plan=$("$gsdem" study plan "$work/ranks.yaml")
echo "$plan"
[ "$(grep -c '^mpirun -np 2 ' <<<"$plan")" = 2 ] || { echo "study_ranks: plan does not start each run with mpirun -np 2"; exit 1; }
OMP_NUM_THREADS=1 "$gsdem" study "$work/ranks.yaml" --jobs 1
for seed in 1 2; do
  python3 - "$work/study/tiny-squeeze/seed-$seed/run.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["status"] == "finished" and j["ranks"]["count"] == 2, (sys.argv[1], j["status"], j.get("ranks"))
print("%s: finished on %d ranks, elements per rank %s" % (sys.argv[1], j["ranks"]["count"], j["ranks"]["elements"]))
PY
done
again=$("$gsdem" study "$work/ranks.yaml" --jobs 1)
grep -q "2 finished earlier, 0 to run" <<<"$again" || { echo "study_ranks: run again: $again"; exit 1; }
echo "study_ranks: passed"
