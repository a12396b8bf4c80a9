#!/usr/bin/env bash
# Where a step's time goes (perf, Debian's linux-perf; this VM gives no hardware counters, so these
# are cpu-clock samples), beside what this machine can do at most: the memory bandwidth of a
# triad, a[i] = b[i] + s c[i], over 3 x 128 MB, and the vector units' multiply-adds, divisions and
# square roots, on 1 and 2 threads. For the 942-element case also the contact law's SIMD loop
# (found in the library's disassembly): its operations per contact, and its share of the kernel.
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

# The vector units at most: 12 independent chains of 8-double multiply-adds (enough to cover two
# pipes' latency), divisions and square roots; the width the solver is built for (-march=native).
cat > "$work/peak.c" <<'C'
#include <omp.h>
#include <stdio.h>
typedef double v8 __attribute__((vector_size(64)));
#define EACH(S) S(0) S(1) S(2) S(3) S(4) S(5) S(6) S(7) S(8) S(9) S(10) S(11)
#define INIT(k) v8 a##k = m * (double)(k + 2);
#define FMA(k) a##k = a##k * m + c;
#define DIV(k) a##k = m / a##k + c;
#define SQRT(k) a##k = __builtin_ia32_sqrtpd512_mask(a##k, a##k, -1, 4) + c;
#define SUM(k) for (int l = 0; l < 8; ++l) s += a##k[l];
static double rate(long iters, int op) { /* G vector-lane operations per s, all threads */
  double total = 0;
#pragma omp parallel reduction(+ : total)
  {
    const v8 m = {1.0000001, 1.0000001, 1.0000001, 1.0000001, 1.0000001, 1.0000001, 1.0000001, 1.0000001};
    const v8 c = m * 1e-9;
    EACH(INIT)
    const double t0 = omp_get_wtime();
    if (op == 0) for (long i = 0; i < iters; ++i) { EACH(FMA) }
    if (op == 1) for (long i = 0; i < iters; ++i) { EACH(DIV) }
    if (op == 2) for (long i = 0; i < iters; ++i) { EACH(SQRT) }
    const double t = omp_get_wtime() - t0;
    double s = 0;
    EACH(SUM)
    total = 8.0 * 12 * iters / t / 1e9 + (s == 0.5); /* s keeps the chains alive */
  }
  return total;
}
int main(void) {
  const long iters[3] = {20000000, 1000000, 1000000};
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
    double best[3] = {0, 0, 0};
    for (int rep = 0; rep < 5; ++rep)
      for (int op = 0; op < 3; ++op) {
        const double x = rate(iters[op], op);
        if (x > best[op]) best[op] = x;
      }
    printf("%d %.1f %.2f %.2f\n", threads, 2 * best[0], best[1], best[2]); /* GFLOP/s, G div/s, G sqrt/s */
  }
  return 0;
}
C
if grep -q avx512f /proc/cpuinfo && gcc -O2 -march=native -fopenmp "$work/peak.c" -o "$work/peak" 2> /dev/null; then
  "$work/peak" > "$work/peak.txt"
else
  : > "$work/peak.txt"  # the probe is written for 512-bit vectors
fi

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

# The contact law's SIMD loop in the 942-element kernel: the loops of the kernel nearly all of whose
# instructions are vector ones; their operations per contact (one vector instruction serves a lane
# per double it holds: a lane is a contact), and the kernel's samples inside them.
python3 - "$(ldd "$gsdem" | awk '/libgsdem_core/ {print $3}')" "$work/dense942.data" > "$work/lanes.txt" <<'PY'
import collections, re, subprocess, sys
lib, data = sys.argv[1:]
kernel = "compute_forces<15u>"  # the paper's effects: damping, friction, cohesion, rolling
dis = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", lib], capture_output=True, text=True).stdout
body, start, inside = [], 0, False
for line in dis.split("\n"):
    m = re.match(r"([0-9a-f]+) <(.*)>:$", line)
    if m:
        inside = kernel in m.group(2) and ".cold" not in m.group(2)
        start = int(m.group(1), 16) if inside else start
        continue
    m = re.match(r"\s*([0-9a-f]+):\s+(\S+)\s*(.*)", line)
    if inside and m:
        body.append((int(m.group(1), 16), m.group(2), m.group(3)))
at = {a: k for k, (a, _, _) in enumerate(body)}
loops = []  # (first, last) address of each loop that is nearly all vector instructions
for k, (a, op, args) in enumerate(body):
    m = re.match(r"([0-9a-f]+) ", args)
    if op.startswith("j") and m and int(m.group(1), 16) in at and int(m.group(1), 16) < a:
        seg = body[at[int(m.group(1), 16)]:k + 1]
        if len(seg) > 60 and sum(bool(re.search("[yz]mm", s[2])) for s in seg) > 0.75 * len(seg):
            loops.append(seg)
if not loops:
    sys.exit(0)
ops = collections.Counter()
for _, op, args in loops[0]:
    if re.search("[yz]mm", args):
        ops["fma" if re.match(r"vfn?m(add|sub)", op) else "div" if op.startswith("vdivpd") else
            "sqrt" if op.startswith("vsqrtpd") else "arith" if re.match(r"v(add|sub|mul|max|min)pd", op) else "other"] += 1
width = 8 if any("zmm" in s[2] for s in loops[0]) else 4
ranges = [(seg[0][0], seg[-1][0]) for seg in loops]
kernel_samples = in_lanes = 0
for line in subprocess.run(["perf", "script", "-i", data, "-F", "ip,sym,symoff"], capture_output=True, text=True).stdout.split("\n"):
    m = re.search(re.escape(kernel) + r"\+0x([0-9a-f]+)", line)
    if m:
        kernel_samples += 1
        in_lanes += any(lo <= start + int(m.group(1), 16) <= hi for lo, hi in ranges)
print(len(loops), len(loops[0]), width, ops["fma"], ops["arith"], ops["div"], ops["sqrt"], kernel_samples, in_lanes)
PY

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
import csv, datetime, json, os, sys
work, md, commit, cpu, mhz, seconds = sys.argv[1:]
bw = dict(line.split() for line in open(os.path.join(work, "triad.txt")))
L = ["# Where a step's time goes", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu} at {float(mhz):.0f} MHz, 2 cores",
     "- command: `bench/profile.sh` (perf record -F 499, cpu-clock samples: the VM exposes no hardware counters)",
     f"- memory bandwidth (triad over 3 x 128 MB, best of 8): {bw['1']} GB/s on 1 thread, {bw['2']} GB/s on 2"]
peak = {l.split()[0]: [float(v) for v in l.split()[1:]] for l in open(os.path.join(work, "peak.txt"))}
if peak:
    L.append("- vector units (8 doubles, 12 independent chains, best of 5): multiply-adds " +
             f"{peak['1'][0]:.0f} GFLOP/s on 1 thread, {peak['2'][0]:.0f} on 2; divisions {peak['1'][1]:.2f} G/s and square "
             f"roots {peak['1'][2]:.2f} G/s on 1 thread")
L.append("")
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
    kernel_share = 0
    for line in open(os.path.join(work, key + ".txt")):
        parts = line.split(None, 2)
        if len(parts) == 3 and parts[0].endswith("%"):
            L.append(f"| {parts[0]} | `{parts[2].split('  ')[0].strip()[:110]}` |")
            if "compute_forces<15u>" in parts[2]:
                kernel_share = float(parts[0].rstrip("%")) / 100
    L.append("")
    lanes = open(os.path.join(work, "lanes.txt")).read().split() if key == "dense942" else []
    if lanes and kernel_share:
        loops, size, width, fma, arith, div, sqrt, samples, in_lanes = map(int, lanes)
        flops = 2 * fma + arith + div + sqrt
        rows = [r for r in csv.DictReader(open(os.path.join(work, run, "history.csv")))]
        contacts = sum(float(r["contacts"]) for r in rows) / len(rows) * ph["steps"]  # pair contacts
        law_s = ph["wall_s"] * kernel_share * in_lanes / max(1, samples)
        L += [f"The contact law's SIMD loop ({loops} in the kernel, {size} instructions, {width} contacts an iteration): "
              f"{flops} flops per contact ({fma} multiply-adds, {arith} adds and multiplies, {div} divisions, {sqrt} square "
              f"roots), {100 * in_lanes / max(1, samples):.0f} % of the kernel's samples. {contacts / ph['wall_s'] / 1e6:.1f} "
              f"million contacts per second: {contacts * flops / ph['wall_s'] / 1e9:.1f} GFLOP/s over the step, "
              f"{contacts * flops / law_s / 1e9:.1f} GFLOP/s inside the law's loop"]
        if peak:
            bound = contacts * (div / peak["1"][1] + sqrt / peak["1"][2]) / 1e9
            L[-1] += (f", against the core's {peak['1'][0]:.0f}; its divisions and square roots alone would take "
                      f"{100 * bound / law_s:.0f} % of the loop's time")
        L[-1] += "."
        L.append("")
open(md, "w").write("\n".join(L))
print("\n".join(L))
PY
