"""What the tests of runs on several ranks share: running gsdem in one process or under mpirun, and
reading a run's snapshots, whole or in pieces (pvpython's VTK)."""
import json
import os
import re
import signal
import subprocess
import time

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPPolyDataReader

# pvpython is an MPI program itself (a singleton): its launcher's variables would make each gsdem
# below, and each mpirun, a part of pvpython's job.
ENV = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PMI_"))}
ENV["OMP_NUM_THREADS"] = "1"


def run(gsdem, mpirun, scene_file, out, ranks=1, threads=1, extra=(), restart=False):
    """gsdem run SCENE -o OUT (or --restart OUT) on `ranks` ranks (one process without mpirun); its
    run.json."""
    cmd = [gsdem, "run", str(scene_file), "--restart" if restart else "-o", str(out), "-q", "--threads", str(threads),
           *extra]
    if ranks > 1:
        cmd = [*mpirun, "-np", str(ranks), *cmd]
    done = subprocess.run(cmd, env=ENV, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit("failed (%d): %s\n%s%s" % (done.returncode, " ".join(cmd), done.stdout, done.stderr))
    return json.loads((out / "run.json").read_text())


def stop_after_rows(cmd, out, ranks, rows):
    """Runs `cmd` (a gsdem run into `out`, under mpirun when ranks > 1) and stops it by SIGTERM to
    each of its processes once history.csv has more than `rows` rows (the ranks agree on a step and
    each writes its checkpoint); run.json must then say stopped."""
    job = subprocess.Popen(cmd, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    for _ in range(1200):
        if (out / "history.csv").exists() and sum(1 for _ in open(out / "history.csv")) > rows:
            break
        time.sleep(0.02)
    if ranks == 1:
        job.send_signal(signal.SIGTERM)
    else:  # its ranks themselves (mpirun forwards a signal only after a while)
        ranks_pids = subprocess.run(["pgrep", "-P", str(job.pid), "-f", "gsdem run"], capture_output=True, text=True)
        for pid in ranks_pids.stdout.split():
            os.kill(int(pid), signal.SIGTERM)
    job.wait(timeout=120)
    status = json.loads((out / "run.json").read_text())["status"]
    if status != "stopped":
        raise SystemExit("%s: run.json says %s, not stopped\n%s" % (out, status, job.stderr.read().decode()))


def snapshots(out, series="particles"):
    """The (time, file) entries of a run's particles.pvd (or walls.pvd)."""
    text = (out / (series + ".pvd")).read_text()
    return [(float(t), out / f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


def read(path):
    """A snapshot's vtkPolyData, whole (.vtp) or its pieces as one (.pvtp)."""
    reader = vtkXMLPPolyDataReader() if path.suffix == ".pvtp" else vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def particles(path):
    """id -> (x, y, z, radius) of a snapshot; fails on an id twice."""
    pd = read(path)
    ids, radius = pd.GetPointData().GetArray("id"), pd.GetPointData().GetArray("radius")
    out = {}
    for i in range(pd.GetNumberOfPoints()):
        k = int(ids.GetTuple1(i))
        if k in out:
            raise SystemExit("%s: id %d twice" % (path, k))
        out[k] = (*pd.GetPoint(i), radius.GetTuple1(i))
    return out


def check_snapshots(out, count):
    """Every snapshot of the run holds each id of 0..count-1 once."""
    for _, f in snapshots(out):
        p = particles(f)
        if sorted(p) != list(range(count)):
            raise SystemExit("%s: %d elements, ids %s..., not each of 0..%d once" % (f, len(p), sorted(p)[:5], count - 1))
