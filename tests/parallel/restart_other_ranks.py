"""A run continued on another rank count than the one that wrote its checkpoints
(examples/tiny-squeeze.yaml, stopped by SIGTERM early in the squeeze):
 - written on 2 ranks, continued on 3 and 4 ranks and in one process;
 - written in one process, continued on 2 ranks;
 - continued on 3 ranks, stopped again and continued on 2: the 3 ranks' checkpoints are the newest,
   and they are the ones taken;
 - on 3 ranks with another run's checkpoint as each rank's newest: it is named and passed over.
Each continued run finishes with: history.csv the uninterrupted run's byte for byte up to the
checkpoint, its next sample within 1e-9 (relative) of the uninterrupted run's, its final void within
0.01 of it (round-off alone, as between thread counts, moves this 300-element bed's final void by up
to 0.01: ranks_run.py); every snapshot holding each id once; run.json's restart naming both rank
counts.

    pvpython restart_other_ranks.py GSDEM SCENE WORK_DIR MPIRUN...
"""
import csv
import json
import os
import pathlib
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ranks_common import ENV, check_snapshots, stop_after_rows
import ranks_common

gsdem, scene, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
mpirun = sys.argv[4:]
OPTS = ["--set", "output.checkpoint_every_s=0.05", "--set", "phases.1.speed_m_per_s=0.05"]


def command(out, ranks, restart=False):
    cmd = [gsdem, "run", str(scene), "-q", "--threads", "1", *OPTS]
    cmd += ["--restart", str(out)] if restart else ["-o", str(out)]
    return [*mpirun, "-np", str(ranks), *cmd] if ranks > 1 else cmd


def history(out):
    with open(out / "history.csv") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def stopped_run(out, ranks, rows, restart=False):
    """The run started (or continued), stopped once history.csv has more than `rows` rows."""
    stop_after_rows(command(out, ranks, restart), out, ranks, rows)


def continued(stopped, out, ranks):
    """A copy of `stopped` continued on `ranks` ranks; its run.json."""
    shutil.copytree(stopped, out)
    done = subprocess.run(command(out, ranks, restart=True), env=ENV, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit("continuing %s on %d ranks failed:\n%s" % (out, ranks, done.stderr))
    return json.loads((out / "run.json").read_text()), done.stderr


def close(a, b, rel):
    a, b = float(a), float(b)
    return abs(a - b) <= rel * max(abs(a), abs(b)) + 1e-300


def same_run(ref, out, ranks_before, ranks, stopped=None):
    """`out` continued from `stopped` (a copy of it) against the uninterrupted run `ref`. Without
    `stopped`, the stopped run was `ref` up to its checkpoint: the samples before it are `ref`'s and
    the next one within 1e-9 of it."""
    j = json.loads((out / "run.json").read_text())
    restart = j["restarts"][-1]
    if j["status"] != "finished" or (restart["ranks_before"], restart["ranks"]) != (ranks_before, ranks):
        raise SystemExit("%s: %s, restart %s" % (out, j["status"], restart))
    head, want = history(ref)
    _, got = history(out)
    if len(got) != len(want):
        raise SystemExit("%s: %d samples, the uninterrupted run %d" % (out, len(got), len(want)))
    t_saved = restart["time_s"]
    kept = history(stopped)[1] if stopped else want
    before = [k for k, row in enumerate(kept) if float(row[0]) <= t_saved]
    for k in before:
        if got[k] != kept[k]:
            raise SystemExit("%s: sample %d (t = %s s), before the checkpoint, differs" % (out, k, kept[k][0]))
    nxt = before[-1] + 1
    for c, name in enumerate(head):
        if not stopped and name != "phase" and not close(got[nxt][c], want[nxt][c], 1e-9):
            raise SystemExit("%s: the first sample after the checkpoint (t = %s s): %s %s, uninterrupted %s" %
                             (out, want[nxt][0], name, got[nxt][c], want[nxt][c]))
    void = head.index("void_fraction")
    final, final_ref = float(got[-1][void]), float(want[-1][void])
    if abs(final - final_ref) > 0.01:
        raise SystemExit("%s: final void %.4f, uninterrupted %.4f" % (out, final, final_ref))
    check_snapshots(out, element_count)
    print("%d -> %d ranks: continued at t = %.4f s; final void %.8f, uninterrupted %.8f (difference %.1e)"
          % (ranks_before, ranks, t_saved, final, final_ref, abs(final - final_ref)))


shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
ref = {r: work / ("ref_%d" % r) for r in (1, 2)}
for r, out in ref.items():
    subprocess.run(command(out, r), env=ENV, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
element_count = len(ranks_common.particles(ranks_common.snapshots(ref[1])[0][1]))

# Stopped in the squeeze, well before its end (the fill is over after 150 samples).
stopped_run(work / "stopped_2", 2, 250)
for ranks in (3, 1, 4):
    continued(work / "stopped_2", work / ("on_%d" % ranks), ranks)
    same_run(ref[2], work / ("on_%d" % ranks), 2, ranks)

stopped_run(work / "stopped_1", 1, 250)
continued(work / "stopped_1", work / "from_1_on_2", 2)
same_run(ref[1], work / "from_1_on_2", 1, 2)

# 2 ranks, then 3 (stopped again), then 2: from the 3 ranks' newer checkpoints.
shutil.copytree(work / "stopped_2", work / "twice")
stopped_run(work / "twice", 3, 400, restart=True)
continued(work / "twice", work / "twice_on_2", 2)
same_run(ref[2], work / "twice_on_2", 3, 2, stopped=work / "twice")
# A checkpoint of another run of the scene copied in as each rank's newest (the run continued on 3
# ranks above: the same scene, other round-off, so other history rows): the first rank names it,
# every rank passes over it, and the run continues from its own, byte for byte the run that never
# stopped.
ref3 = work / "ref_3"
subprocess.run(command(ref3, 3), env=ENV, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
foreign = work / "foreign"


def foreign_restart():
    shutil.rmtree(foreign, ignore_errors=True)
    shutil.copytree(ref3, foreign)
    for r in range(3):
        own = foreign / "checkpoints" / ("rank_%d_of_3" % r)
        sorted(own.glob("checkpoint_*.gsdc"))[-1].unlink()
        shutil.copy(sorted((work / "on_3" / "checkpoints" / ("rank_%d_of_3" % r)).glob("checkpoint_*.gsdc"))[-1], own)
    return subprocess.run(command(foreign, 3, restart=True), env=ENV, capture_output=True, text=True)


done = foreign_restart()
if done.returncode == 0 and not done.stderr.strip():
    # mpirun now and then loses the first rank's output as the ranks exit (seen once in some ten
    # runs, the warnings printed by hand every time): the same restart once more.
    done = foreign_restart()
if done.returncode != 0 or "is not of this run's outputs" not in done.stderr or "an older one is used" not in done.stderr:
    raise SystemExit("a foreign checkpoint on 3 ranks: exit %d\n%s" % (done.returncode, done.stderr))
for name in ("history.csv", "particles.pvd"):
    if (foreign / name).read_bytes() != (ref3 / name).read_bytes():
        raise SystemExit("a foreign checkpoint on 3 ranks: %s differs from the run that never stopped" % name)
print("3 ranks: another run's checkpoint named and passed over, continued from the run's own: the same files")
print("restart_other_ranks: passed")
