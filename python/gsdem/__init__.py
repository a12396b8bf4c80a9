"""gsdem from Python: green-sand squeeze molding by DEM (docs/python.md).

    import gsdem
    scene = gsdem.Scene.load("examples/squeeze-650.yaml", set={"material.friction": 0.4})
    print(scene.check()["expected_steps"])
    sim = gsdem.Simulation(scene, output="out/x", threads=2)
    sim.run_phase()                     # the fill
    print(sim.time_s, sim.sample()["void_fraction"], sim.positions.shape)
    sim.run()                           # the rest

A bad scene raises gsdem.SceneError (a ValueError) with the message of `gsdem check`, and its
`file`, `line` and `key` where the message names them.
"""
import re

from ._gsdem import Scene, Simulation
from ._gsdem import SceneError as _SceneError

__all__ = ["Scene", "Simulation", "SceneError"]

SceneError = _SceneError

# "scene 'FILE' line N: KEY: message" or "scene 'FILE' (--set): KEY: message" (scene_error.hpp).
_WHERE = re.compile(r"scene '(?P<file>[^']*)'(?: line (?P<line>\d+)| \(--set\))?: (?P<key>[A-Za-z_][\w.\[\]]*): (?P<message>.*)",
                    re.S)


def _where(self):
    """(file, line, key, message) of the error as its text names them (None where it does not)."""
    m = _WHERE.search(str(self))
    if not m:
        return None, None, None, str(self)
    return m.group("file"), int(m.group("line")) if m.group("line") else None, m.group("key"), m.group("message")


SceneError.file = property(lambda self: _where(self)[0])
SceneError.line = property(lambda self: _where(self)[1])
SceneError.key = property(lambda self: _where(self)[2])
SceneError.message = property(lambda self: _where(self)[3])
