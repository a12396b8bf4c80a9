# Sourced by the benches of the dense squeeze from a settled fill (mpi.sh, mpi_rebalance.sh), after
# widened_flask.sh: `dense_stretch GSDEM N WORK` fills the paper's #650 bed widened to N elements to
# rest once in one process (WORK/fill) and writes WORK/stretch.yaml, the scene of a stretch of its
# squeeze from that packing: 0.02 s of plate travel at 0.2 m/s, about 1800 steps, every element in
# contact. Run it with "${widened[@]}".
dense_stretch() {
  local gsdem=$1 n=$2 work=$3 root
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  widened_flask "$n"
  OMP_NUM_THREADS=2 "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/fill" --threads 2 --overwrite --quiet \
    "${widened[@]}" --set phases.1.max_time_s=1e-4 --set phases.2.max_time_s=1e-4 --set output.every_s=10 \
    --set output.checkpoint_every_s=0 > /dev/null
  # The squeeze-650 scene from its settled fill (the fill phase's last snapshot), the stretch only.
  python3 - "$root/examples/squeeze-650.yaml" "$work/fill" "$work/stretch.yaml" <<'PY'
import json, re, sys
scene, fill, out = sys.argv[1:]
end = json.load(open(fill + "/run.json"))["phases"][0]["end_s"]
files = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', open(fill + "/particles.pvd").read())
settled = [f for t, f in files if abs(float(t) - end) < 1e-9][0]
text = open(scene).read()
open(out, "w").write(text[:text.index("\nphases:")] + "\ninsertion: {from: %s/%s}\n" % (fill, settled) +
                     "phases:\n  - {type: squeeze, speed_m_per_s: 0.2, target_pressure_Pa: 0.98e6, max_time_s: 0.02}\n"
                     "output: {every_s: 10, history_every_s: 0.001}\n")
PY
}
