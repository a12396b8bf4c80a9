#!/usr/bin/env bash
# Where a step's time goes (perf, Debian's linux-perf; this VM gives no hardware counters, so these
# are cpu-clock samples), beside what this machine can do at most (the memory bandwidth of a
# triad, a[i] = b[i] + s c[i], over 3 x 128 MB on 1 and 2 threads).
#   1. the dense squeeze at 942 elements, 1 thread: bench/scenes/squeeze-942.yaml (the stretch
#      bench/run_bench.sh times) from its settled fill;
#   2. the dense squeeze at 10^5 elements, 2 threads: bench/scale.sh's widened flask filled and
#      squeezed, perf attached for SECONDS (default 30) once the plate is down;
#   3. the falling fill at 10^6 elements, 2 threads: the widened flask's first 1 ms.
# Writes bench/profile.md. Usage: bench/profile.sh [build dir]   (about 8 minutes)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=${1:-$root/build}
gsdem=$build/bin/gsdem
seconds=${SECONDS_PERF:-30}
command -v perf > /dev/null || { echo "profile: perf not found (Debian's linux-perf)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/widened_flask.sh"

# The triad: what the memory streams at most, one and two threads.
cat > "$work/triad.c" <<'C'
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
int main(void) {
  const long n = 16L << 20;  /* 16 Mi doubles: 128 MB an array */
  double *a = malloc(n * 8), *b = malloc(n * 8), *c = malloc(n * 8);
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
#pragma omp parallel for
    for (long i = 0; i < n; ++i) a[i] = 0, b[i] = 1, c[i] = 2;
    double best = 1e30;
    for (int rep = 0; rep < 8; ++rep) {
      const double t0 = omp_get_wtime();
#pragma omp parallel for
      for (long i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
      const double t = omp_get_wtime() - t0;
      if (t < best) best = t;
    }
    printf("%d %.2f\n", threads, 3.0 * 8 * n / best / 1e9); /* GB/s: two reads, one write */
  }
  return a[7] == 7.0 ? 0 : 1;
}
C
gcc -O2 -fopenmp "$work/triad.c" -o "$work/triad"
"$work/triad" > "$work/triad.txt"

profile() {  # name, then the command; its flat profile into $work/NAME.txt
  local name=$1
  shift
  perf record -q -F 499 -o "$work/$name.data" -- "$@" > /dev/null 2>&1
  perf report -q -i "$work/$name.data" --stdio --no-children --sort symbol --percent-limit 1 2> /dev/null |
    grep -v "^$" | head -n 25 > "$work/$name.txt"
}

echo "942 elements, dense squeeze, 1 thread"
"$gsdem" run "$here/scenes/fill-942.yaml" -o "$root/out/bench/fill-942" --overwrite --threads 2 --quiet > /dev/null
profile dense942 "$gsdem" run "$here/scenes/squeeze-942.yaml" -o "$work/sq942" --overwrite --threads 1 --quiet

echo "10^5 elements, dense squeeze, 2 threads (the fill first, a few minutes)"
widened_flask 100000
"$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/d100k" --overwrite --threads 2 --quiet "${widened[@]}" \
  --set output.particles=false --set output.walls=false --set output.checkpoint_every_s=0 > /dev/null &
run=$!
until grep -q ",squeeze," "$work/d100k/history.csv" 2> /dev/null; do sleep 5; done
sleep 10  # the plate on the bed
perf record -q -F 499 -o "$work/dense100k.data" -p "$run" -- sleep "$seconds" > /dev/null 2>&1
kill "$run" 2> /dev/null || true
wait "$run" 2> /dev/null || true
perf report -q -i "$work/dense100k.data" --stdio --no-children --sort symbol --percent-limit 1 2> /dev/null |
  grep -v "^$" | head -n 25 > "$work/dense100k.txt"

echo "10^6 elements, falling fill, 2 threads"
widened_flask 1000000
profile fill1m "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/f1m" --overwrite --threads 2 --quiet \
  "${widened[@]}" --set "phases=[{type: fill, min_time_s: 0.001, max_time_s: 0.001}]" \
  --set output.particles=false --set output.walls=false --set output.checkpoint_every_s=0

commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work" "$here/profile.md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" \
  "$(grep -m1 'cpu MHz' /proc/cpuinfo | sed 's/.*: //')" "$seconds" <<'PY'
import datetime, json, os, sys
work, md, commit, cpu, mhz, seconds = sys.argv[1:]
bw = dict(line.split() for line in open(os.path.join(work, "triad.txt")))
L = ["# Where a step's time goes", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu} at {float(mhz):.0f} MHz, 2 cores",
     "- command: `bench/profile.sh` (perf record -F 499, cpu-clock samples: the VM exposes no hardware counters)",
     f"- memory bandwidth (triad over 3 x 128 MB, best of 8): {bw['1']} GB/s on 1 thread, {bw['2']} GB/s on 2", ""]
cases = [("dense942", "942 elements, the dense squeeze (bench/scenes/squeeze-942.yaml), 1 thread", "sq942"),
         ("dense100k", f"10^5 elements, the dense squeeze (widened flask), 2 threads, {seconds} s of it", None),
         ("fill1m", "10^6 elements, the falling fill's first 1 ms (widened flask), 2 threads", "f1m")]
for key, title, run in cases:
    L += [f"## {title}", ""]
    if run and os.path.exists(os.path.join(work, run, "run.json")):
        j = json.load(open(os.path.join(work, run, "run.json")))
        ph = j["phases"][0]
        ns = 1e9 * ph["wall_s"] / max(1, ph["steps"] * j["element_count"])
        L += [f"{ph['steps']} steps in {ph['wall_s']:.2f} s: {ns:.0f} ns per element-step", ""]
    L += ["| share of samples | function |", "| --- | --- |"]
    for line in open(os.path.join(work, key + ".txt")):
        parts = line.split(None, 2)
        if len(parts) == 3 and parts[0].endswith("%"):
            L.append(f"| {parts[0]} | `{parts[2].split('  ')[0].strip()[:110]}` |")
    L.append("")
open(md, "w").write("\n".join(L))
print("\n".join(L))
PY
