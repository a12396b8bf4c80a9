#!/usr/bin/env bash
# How the cost grows with the element count: the #650 squeeze's flask widened so that 10^3 to 10^6
# elements fill it as 942 fill the paper's (radius 25 mm x sqrt(N / 942), the same 170 mm height,
# the sand identified for N elements and N / 942 times the solid volume, eq. 4-6: the same element
# sizes as the 942-element table), the first 1 ms of the fill (the elements
# falling from their random insertion, few contacts). For each N: the set-up (reading the scene,
# inserting N elements without overlap, the first neighbour list), the time per step and per
# element-step, the peak memory and what it is per element beyond the 942-element run, the bytes
# of a snapshot per element, and the time of a snapshot (the same run without the particle output
# against with it, 6 snapshots), the bytes and time of a checkpoint (a third run with one, at its
# end). Two threads. Writes bench/scale.md and bench/scale.png.
# Usage: [COUNTS="942 ... 3000000"] [REPS=3] bench/scale.sh [build dir]   (about 3 minutes; 6 with 3 x 10^6)
# The time per step is the best of REPS runs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/widened_flask.sh"
counts=${COUNTS:-"942 10000 100000 1000000"}
reps=${REPS:-3}
: > "$work/rows"
for n in $counts; do
  widened_flask "$n"
  common=(--threads 2 --quiet --overwrite "${widened[@]}"
          --set "phases=[{type: fill, min_time_s: 0.001, max_time_s: 0.001}]"
          --set output.every_s=0.0002 --set output.history_every_s=0.0005 --set output.walls=false
          --set output.checkpoint_every_s=0)
  echo "$n elements (${widened[*]})"
  /usr/bin/time -f "%M" -o "$work/rss" "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/with" "${common[@]}" > /dev/null
  # The steps' cost from the best of REPS runs without output (a shared machine's noise is slower, never faster).
  for rep in $(seq "$reps"); do
    /usr/bin/time -f "%e" -o "$work/process_s_$rep" "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/without_$rep" \
      "${common[@]}" --set output.particles=false > /dev/null
  done
  best=$(python3 -c 'import json, sys; runs = [json.load(open(sys.argv[1] + "/without_%d/run.json" % r)) for r in range(1, int(sys.argv[2]) + 1)]; print(1 + min(range(len(runs)), key=lambda r: runs[r]["phases"][0]["wall_s"]))' "$work" "$reps")
  rm -rf "$work/without" && mv "$work/without_$best" "$work/without" && cp "$work/process_s_$best" "$work/process_s"
  "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/checkpointed" "${common[@]}" --set output.particles=false \
    --set output.checkpoint_every_s=1 > /dev/null
  checkpoint_bytes=$(stat -c %s "$work"/checkpointed/checkpoints/checkpoint_*.gsdc)
  snapshot_bytes=$(stat -c %s "$work/with/particles/particles_000001.vtp")
  snapshots=$(ls "$work/with/particles" | wc -l)
  python3 - "$n" "$(cat "$work/rss")" "$snapshot_bytes" "$work/with/run.json" "$work/without/run.json" "$snapshots" \
    "$(cat "$work/process_s")" "$work/checkpointed/run.json" "$checkpoint_bytes" >> "$work/rows" <<'PY'
import json, sys
n, rss_kB, snap_bytes, with_path, without_path, snapshots, process_s, checkpointed_path, checkpoint_bytes = sys.argv[1:]
w, wo, ck = (json.load(open(p)) for p in (with_path, without_path, checkpointed_path))
fill = wo["phases"][0]
# Everything but the steps: reading the scene, the insertion, the first list, the start and the end.
setup_s = float(process_s) - fill["wall_s"]
per_step_s = fill["wall_s"] / fill["steps"]
# The snapshots (every 0.2 ms of the fill): the difference of the two runs' wall times.
snapshot_s = max(0.0, (w["wall_time_s"] - wo["wall_time_s"]) / int(snapshots))
# The checkpoint at the end (with the syncs): the third run's wall time against the run without.
checkpoint_s = max(0.0, ck["wall_time_s"] - wo["wall_time_s"])
print(n, setup_s, per_step_s, per_step_s / int(n), int(rss_kB) / 1024, int(snap_bytes), snapshot_s, fill["steps"],
      w["final"]["contacts"] / int(n), int(checkpoint_bytes), checkpoint_s)
PY
done
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
/usr/bin/python3 - "$work/rows" "$here/scale.md" "$here/scale.png" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" <<'PY'
import datetime, os, sys
rows_path, md, png, commit, cpu = sys.argv[1:]
rows = [line.split() for line in open(rows_path)]
rows = [(int(r[0]), *map(float, r[1:5]), int(r[5]), float(r[6]), int(r[7]), float(r[8]), int(r[9]), float(r[10]))
        for r in rows]
base_n, base_rss = rows[0][0], rows[0][4]
L = ["# The cost against the element count", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, 2 threads",
     "- command: `" + (f"COUNTS=\"{os.environ['COUNTS']}\" " if os.environ.get("COUNTS") else "") + "bench/scale.sh` (examples/squeeze-650.yaml with `sand.elements` = N, `sand.solid_volume_m3`",
     "  N / 942 times the 942 elements' (the same element sizes) and the flask's radius 25 mm x sqrt(N / 942):",
     "  the paper's flask widened; the first 1 ms of the fill, elements falling from their random insertion;",
     f"  the time per step the best of {os.environ.get('REPS', '3')} runs)",
     "- memory per element: (peak RSS - the 942-element run's) / (N - 942); snapshot: particles only, zlib",
     "  compressed float64 (docs/output.md); its time: the run with the particle output against the run without,",
     "  over its 6 snapshots (every 0.2 ms); checkpoint: the one a run writes at its end (docs/output.md), its",
     "  time with the syncs (the run with it against the run without).", "",
     "| elements | set-up s | ms per step | ns per element-step | peak RSS MB | bytes per element beyond 942's | snapshot MB | bytes per element | s per snapshot | checkpoint MB | s per checkpoint | contacts per element |",
     "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
for n, setup, step, per_el, rss, snap, snap_s, steps, contacts, ck_bytes, ck_s in rows:
    beyond = "" if n == base_n else f"{(rss - base_rss) * 1024 * 1024 / (n - base_n):.0f}"
    L.append(f"| {n} | {setup:.3f} | {step * 1e3:.3f} | {per_el * 1e9:.1f} | {rss:.0f} | {beyond} | {snap / 1e6:.2f} | "
             f"{snap / n:.0f} | {snap_s:.3f} | {ck_bytes / 1e6:.2f} | {ck_s:.3f} | {contacts:.2f} |")
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
ns = [r[0] for r in rows]
fig, ax = plt.subplots(figsize=(7, 4.5))
ax.loglog(ns, [r[2] for r in rows], "o-", label="time per step (s)")
ax.loglog(ns, [r[1] for r in rows], "s-", label="set-up: insertion and first list (s)")
ax.loglog(ns, [r[6] for r in rows], "^-", label="time per snapshot (s)")
ax.loglog(ns, [r[4] / 1024 for r in rows], "d-", label="peak memory (GB)")
ax.loglog(ns, [max(r[10], 1e-4) for r in rows], "v-", label="time per checkpoint (s)")
ref = rows[-1][2] / ns[-1]
ax.loglog(ns, [ref * n for n in ns], "k:", label="proportional to N")
ax.set_xlabel("elements N")
ax.set_title("gsdem against the element count (#650, 2 threads)")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(png, dpi=120)
PY
