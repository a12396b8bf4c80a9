"""gsdem from Python: green-sand squeeze molding by DEM (docs/python.md).

    import gsdem
    scene = gsdem.Scene.load("examples/squeeze-650.yaml", set={"material.friction": 0.4})
    print(scene.check()["expected_steps"])
    sim = gsdem.Simulation(scene, output="out/x", threads=2)
    sim.run_phase()                     # the fill
    print(sim.time_s, sim.sample()["void_fraction"], sim.positions.shape)
    sim.run(callback=lambda s: print(s.time_s), every_steps=10000)   # the rest

A bad scene raises gsdem.SceneError (a ValueError) with the message of `gsdem check`, and its
`file`, `line` and `key` where the message names them. Studies and calibration: gsdem.study.run,
gsdem.study.collect, gsdem.calibrate. A state as VTK data: gsdem.to_vtk(sim).
"""
import os
import re
import shutil

from . import _gsdem
from ._gsdem import Scene, SceneError, Simulation

__all__ = ["Scene", "Simulation", "SceneError", "study", "calibrate", "to_vtk", "program"]

# "scene 'FILE' line N: KEY: message" or "scene 'FILE' (--set): KEY: message" (scene_error.hpp).
_WHERE = re.compile(r"scene '(?P<file>[^']*)'(?: line (?P<line>\d+)| \(--set\))?: (?P<key>[A-Za-z_][\w.\[\]]*): "
                    r"(?P<message>.*)", re.S)


def _where(error):
    """(file, line, key, message) of the error as its text names them (None where it does not)."""
    m = _WHERE.search(str(error))
    if not m:
        return None, None, None, str(error)
    return m.group("file"), int(m.group("line")) if m.group("line") else None, m.group("key"), m.group("message")


SceneError.file = property(lambda self: _where(self)[0])
SceneError.line = property(lambda self: _where(self)[1])
SceneError.key = property(lambda self: _where(self)[2])
SceneError.message = property(lambda self: _where(self)[3])


def program():
    """The gsdem program the studies and calibration run: $GSDEM_BIN, else beside this package
    (build/bin of the build tree, PREFIX/bin of an install), else gsdem on the PATH."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [os.environ.get("GSDEM_BIN"),
                  os.path.join(here, "..", "..", "bin", "gsdem"),                # build/python/gsdem
                  os.path.join(here, "..", "..", "..", "..", "bin", "gsdem"),    # PREFIX/lib/python3/dist-packages/gsdem
                  shutil.which("gsdem")]
    for c in candidates:
        if c and os.access(c, os.X_OK):
            return os.path.abspath(c)
    raise RuntimeError("gsdem: the gsdem program was not found (set GSDEM_BIN)")


class study:
    """Studies (docs/studies.md): many runs of scenes x sweeps x seeds, as `gsdem study` runs them."""

    @staticmethod
    def run(path, jobs=1, out=""):
        """Runs what is left of the study (resumable) and aggregates it: a dict with done_before,
        ran, failed (label, error) and runs (collect's records)."""
        return _gsdem._study_run(path, out, jobs, program())

    @staticmethod
    def collect(path, out=""):
        """The study's runs as records: a dict per run with its group, label, status, error and every
        metric of runs.csv (NaN where not known)."""
        return _gsdem._study_collect(path, out)


def calibrate(scene, target_fill_void=0.60, tolerance=0.005, seeds=3, out=None, jobs=1, write=None, set=None):
    """The cohesion strength that gives the scene's fill the target void fraction over its seeds
    (gsdem calibrate, docs/calibration.md). scene: a Scene or a scene file's path. Returns a dict:
    key, strength, fill_void (the mean), fill_void_sd, converged, best, points (every strength
    tried); write: also write the calibrated scene there."""
    if isinstance(scene, Scene):
        # The resolved scene as a file: the runs are processes of the program.
        out = out or os.path.join("out", "calibrate", scene.name)
        os.makedirs(out, exist_ok=True)
        path = os.path.join(out, "scene.yaml")
        with open(path, "w") as f:
            f.write(scene.echo())
        name = scene.name
    else:
        path, name = scene, os.path.splitext(os.path.basename(scene))[0]
    out = out or os.path.join("out", "calibrate", name)
    return _gsdem._calibrate(path, set or {}, target_fill_void, tolerance, seeds, out, jobs, program(), write or "")


def to_vtk(sim):
    """The run's state now as a vtkPolyData of the VTK in this process (ParaView's in pvpython):
    the elements as points with the output contract's point arrays id, radius, layer, velocity
    and force (docs/output.md), copied."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    pd = vtkPolyData()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(sim.positions), deep=True))
    pd.SetPoints(points)
    n = sim.positions.shape[0]
    cells = vtkCellArray()  # a vertex per element, so that every view draws them
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(n + 1, dtype=np.int64), deep=True),
                  numpy_to_vtkIdTypeArray(np.arange(n, dtype=np.int64), deep=True))
    pd.SetVerts(cells)
    for name, values in (("id", sim.ids), ("radius", sim.radii), ("layer", sim.layers),
                         ("velocity", sim.velocities), ("force", sim.forces)):
        a = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
        a.SetName(name)
        pd.GetPointData().AddArray(a)
    pd.GetPointData().SetActiveScalars("layer")
    return pd
