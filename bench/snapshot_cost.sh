#!/usr/bin/env bash
# What a snapshot costs with each compressor (output.compression: zlib, lz4, none), at 10^5 and
# 10^6 elements: bench/scale.sh's widened flask, the first 1 ms of the fill, the particles written
# every 0.2 ms (6 snapshots). Per snapshot: bytes, and the time (the run's wall time against the same
# run without the particle output, over the 6). Two threads. Writes bench/snapshot_cost.md.
# Usage: bench/snapshot_cost.sh [build dir]   (about 4 minutes)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/widened_flask.sh"
: > "$work/rows"
for n in 100000 1000000; do
  widened_flask "$n"
  common=(--threads 2 --quiet --overwrite "${widened[@]}" --set "phases=[{type: fill, min_time_s: 0.001, max_time_s: 0.001}]"
          --set output.every_s=0.0002 --set output.history_every_s=0.0005 --set output.walls=false
          --set output.checkpoint_every_s=0)
  echo "$n elements: without snapshots"
  "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/without" "${common[@]}" --set output.particles=false > /dev/null
  for c in zlib lz4 none; do
    echo "$n elements: $c"
    "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/$c" "${common[@]}" --set "output.compression=$c" > /dev/null
    python3 - "$n" "$c" "$work/$c" "$work/without/run.json" >> "$work/rows" <<'PY'
import glob, json, os, sys
n, c, d, without = sys.argv[1:]
files = sorted(glob.glob(os.path.join(d, "particles", "*.vtp")))
w, wo = json.load(open(os.path.join(d, "run.json"))), json.load(open(without))
print(n, c, sum(os.path.getsize(f) for f in files) / len(files), max(0.0, (w["wall_time_s"] - wo["wall_time_s"]) / len(files)))
PY
  done
done
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work/rows" "$here/snapshot_cost.md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" <<'PY'
import datetime, sys
rows_path, md, commit, cpu = sys.argv[1:]
rows = [l.split() for l in open(rows_path)]
L = ["# What a snapshot costs with each compressor", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, 2 threads",
     "- command: `bench/snapshot_cost.sh` (bench/scale.sh's widened flask, the first 1 ms of the fill, the particles",
     "  every 0.2 ms; time: the run's wall time against the run without the particle output, per snapshot)", "",
     "| elements | output.compression | MB per snapshot | bytes per element | s per snapshot | MB/s |",
     "| --- | --- | --- | --- | --- | --- |"]
for n, c, b, s in rows:
    n, b, s = int(n), float(b), float(s)
    L.append(f"| {n} | {c} | {b / 1e6:.1f} | {b / n:.0f} | {s:.3f} | {b / 1e6 / s if s > 0 else float('nan'):.0f} |")
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
