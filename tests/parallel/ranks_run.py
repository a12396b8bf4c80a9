"""A run on several ranks against the same run in one process: examples/tiny-squeeze.yaml.

1. From the one-process run's settled fill (insertion.from), a short stretch of the squeeze (about
   500 steps, every element in contact) on 1, 2, 3 and 4 ranks (4: 2 x 2 columns, so the corners
   have ghosts): at every snapshot each id once, and every position within 1e-9 of the smallest
   radius of the one-process run's. The growth of the difference is printed. The same on 2 and 4
   ranks with rolling resistance and drag, with velocity Verlet at a fixed step, the fill going on
   (run.json's mean surface after it), and a rammer dropped onto the bed (the ram phase); the final
   sample in run.json the one process's to 1e-9.
   With the GreenSand plugin: its run reader gives the two-rank stretch's pieces as the one
   snapshot of the one-process run (ids, positions, layers) and Void Fraction the same void.
2. The whole run (fill, squeeze, hold) on 2, 3 and 4 ranks, and on 3 with --rebalance: each id
   once in every snapshot, the element count kept, and the final void fraction within the spread
   of one-process runs of five seeds on one and on two threads (round-off alone, one thread against two, moves this 300-element
   bed's final void by up to 0.01: the spread is that of seeds and round-off together).

    pvpython ranks_run.py GSDEM SCENE WORK_DIR PLUGIN|- MPIRUN...
    (PLUGIN: the GreenSand plugin's library, - for none; MPIRUN: mpirun and its options, no -np)
"""
import math
import os
import pathlib
import shutil
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ranks_common import check_snapshots, particles, snapshots
import ranks_common

gsdem, scene, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
plugin = sys.argv[4] if sys.argv[4] != "-" else None
mpirun = sys.argv[5:]


def run(out, ranks=1, scene_file=scene, threads=1, extra=()):
    return ranks_common.run(gsdem, mpirun, scene_file, out, ranks, threads, extra)


shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)

# The one-process run, and its settled fill as the packing the squeeze stretch starts from.
alone = run(work / "alone")
count = alone["element_count"]
fill_end = alone["phases"][0]["end_s"]
fill = [f for t, f in snapshots(work / "alone") if abs(t - fill_end) < 1e-9][0]
text = scene.read_text()
SQUEEZE = "  - {type: squeeze, speed_m_per_s: 0.2, target_pressure_Pa: 0.98e6, max_time_s: 0.009}\n"
# Each stretch: its phases, --set options, and the rank counts it runs on besides one process.
STRETCHES = [
    ("the squeeze", SQUEEZE, [], (2, 3, 4)),
    ("the squeeze with rolling resistance and drag", SQUEEZE,
     ["--set", "effects=[hcss, damping, friction, cohesion, gravity, rolling, drag]",
      "--set", "material.rolling_friction=0.1"], (2, 4)),
    ("the squeeze, velocity Verlet at a fixed step", SQUEEZE,
     ["--set", "time_step.integrator=velocity_verlet", "--set", "time_step.adaptive=false"], (2, 4)),
    ("the fill going on", "  - {type: fill, min_time_s: 0.009, max_time_s: 0.009}\n", [], (2, 4)),
    ("a rammer's drop onto the bed",
     "  - {type: ram, rammer_mass_kg: 6.35, drop_height_m: 0.0005, start_gap_m: 0.0001, drops: 1, max_time_s: 0.009}\n", [], (2, 4)),
]
r_min = None
for k, (name, phases, options, rank_counts) in enumerate(STRETCHES):
    from_fill = work / ("from_fill_%d.yaml" % k)
    from_fill.write_text(text[:text.index("\nphases:")] + "\n"
                         "insertion: {from: %s}\nphases:\n%s"
                         "output: {every_s: 0.001, history_every_s: 0.0001}\n" % (fill, phases))
    runs = {}
    for ranks in (1, *rank_counts):
        out = work / ("stretch_%d_%d" % (k, ranks))
        j = run(out, ranks, from_fill, extra=options)
        check_snapshots(out, count)
        runs[ranks] = (j, {t: particles(f) for t, f in snapshots(out)})
    reference, alone_steps = runs[1][1], runs[1][0]["steps"]
    r_min = min(r for *_, r in next(iter(reference.values())).values())
    for ranks in rank_counts:
        j, snaps = runs[ranks]
        if j["steps"] != alone_steps:
            raise SystemExit("%s took %d steps on %d ranks, %d in one process" % (name, j["steps"], ranks, alone_steps))
        growth = []
        for t, p in snaps.items():
            q = reference[t]
            worst = max(math.dist(p[i][:3], q[i][:3]) for i in q) / r_min
            growth.append("%.2g" % worst)
            if worst > 1e-9:
                raise SystemExit("%s on %d ranks, t = %.6g s: a position %.3g of the smallest radius from one process's" %
                                 (name, ranks, t, worst))
        print("%s, %d steps on %d ranks: largest distance from one process, over r_min, per snapshot: %s" %
              (name, alone_steps, ranks, " ".join(growth)))
        # run.json's whole-bed figures: the final sample, and after a fill its mean surface.
        for key in ("void_fraction", "plate_pressure_Pa", "kinetic_energy_J"):
            a, b = runs[1][0]["final"][key], j["final"][key]
            if abs(a - b) > 1e-9 * max(abs(a), 1e-12):
                raise SystemExit("%s on %d ranks: final %s %.12g, one process %.12g" % (name, ranks, key, b, a))
        for key in ("fill_mean_surface_m", "void_fraction_after_fill_by_mean_surface"):
            if key in runs[1][0] and abs(runs[1][0][key] - j[key]) > 1e-9 * abs(runs[1][0][key]):
                raise SystemExit("%s on %d ranks: %s %.12g, one process %.12g" % (name, ranks, key, j[key],
                                                                                   runs[1][0][key]))

if plugin:
    # The run reader on the pieces against the one-process snapshot, and a filter on both.
    from paraview import servermanager as sm
    from paraview.simple import ForceTime, LoadPlugin, OpenDataFile
    LoadPlugin(plugin, ns=globals())  # its readers and filters (VoidFraction) as names here

    def read_run(out):
        src = OpenDataFile(str(out / "run.json"))
        src.UpdatePipelineInformation()
        t = src.TimestepValues[-1]
        at = ForceTime(Input=src, ForcedTime=t, IgnorePipelineTime=1)
        pd = sm.Fetch(at)
        d = pd.GetPointData()
        elements = {int(d.GetArray("id").GetTuple1(i)): (pd.GetPoint(i), int(d.GetArray("layer").GetTuple1(i)))
                    for i in range(pd.GetNumberOfPoints())}
        vf = VoidFraction(Input=at, ComputeVoxels=0, ComputeProfile=0)
        vf.UpdatePipeline(t)
        return pd.GetNumberOfPoints(), elements, sm.Fetch(vf).GetColumnByName("void_fraction").GetValue(0)

    n1, one, void1 = read_run(work / "stretch_0_1")
    n2, two, void2 = read_run(work / "stretch_0_2")
    if n1 != count or n2 != count or sorted(two) != sorted(one):
        raise SystemExit("the run reader: %d and %d elements, not each id of %d once" % (n1, n2, count))
    worst = max(math.dist(one[k][0], two[k][0]) for k in one) / r_min
    if worst > 1e-9 or any(one[k][1] != two[k][1] for k in one) or abs(void1 - void2) > 1e-9:
        raise SystemExit("the run reader on the pieces: positions %.3g of r_min apart, void %.12g against %.12g" %
                         (worst, void2, void1))
    print("the run reader on 2 ranks' pieces: the one-process snapshot (positions %.2g of r_min, layers the same), "
          "Void Fraction %.6f against %.6f" % (worst, void2, void1))

# The whole run on several ranks, against the spread of seeds and round-off in one process.
voids = [alone["final"]["void_fraction"]]
for seed in range(1, 6):
    for threads in (1, 2):
        if (seed, threads) != (1, 1):
            j = run(work / ("seed_%d_%d" % (seed, threads)), threads=threads, extra=("--set", "seed=%d" % seed))
            voids.append(j["final"]["void_fraction"])
mean, sd = statistics.mean(voids), statistics.stdev(voids)
print("one process, seeds 1-5 on 1 and 2 threads: final void %.4f +- %.4f" % (mean, sd))
# The last one rebalanced every 100 steps (whether it moves the columns depends on this machine's
# timing): the same checks, and run.json's record of each move.
for ranks, extra in ((2, ()), (3, ()), (4, ()), (3, ("--rebalance", "100"))):
    out = work / ("whole_%d%s" % (ranks, "_rebalanced" if extra else ""))
    j = run(out, ranks, extra=extra)
    check_snapshots(out, count)
    moves = j["ranks"]["rebalances"]
    if not extra and moves:
        raise SystemExit("%d ranks, not asked to rebalance: run.json lists rebalances %s" % (ranks, moves))
    for m in moves:
        if not (m["step"] > 0 and m["time_s"] > 0 and m["slowest_over_mean"] > 1.1):
            raise SystemExit("%d ranks: a rebalance recorded as %s" % (ranks, m))
    if extra:
        print("rebalanced every 100 steps: %d moves of the columns, slowest stepping over the mean %.2f at the end"
              % (len(moves), j["ranks"]["slowest_stepping_over_mean"]))
    void = j["final"]["void_fraction"]
    layout = j["ranks"]
    if layout["count"] != ranks or sum(layout["elements"]) != count:
        raise SystemExit("%d ranks: run.json's ranks %s do not hold the %d elements" % (ranks, layout, count))
    if j["status"] != "finished" or not j["target_pressure_reached"]:
        raise SystemExit("%d ranks: the run %s without reaching the target pressure" % (ranks, j["status"]))
    print("whole run on %d ranks: final void %.4f (%.1f sd from the mean), elements per rank %s, ghosts %s" %
          (ranks, void, (void - mean) / sd, layout["elements"], layout["ghosts"]))
    if abs(void - mean) > 3 * sd:
        raise SystemExit("%d ranks: final void %.4f, beyond 3 sd of one process's %.4f +- %.4f" % (ranks, void, mean, sd))
print("ranks_run: passed")
