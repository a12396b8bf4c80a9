"""A parameter scan in ten lines: the final void fraction of a squeeze against the sand's friction.

    PYTHONPATH=build/python python3 pipelines/python/parameter_scan.py examples/tiny-squeeze.yaml 0.2 0.5 0.8
"""
import sys

import gsdem

scene_file, frictions = sys.argv[1], [float(f) for f in sys.argv[2:]] or [0.3, 0.5, 0.7]
for mu in frictions:
    sim = gsdem.Simulation(gsdem.Scene.load(scene_file, set={"material.friction": mu}), threads=2)
    sim.run()
    print("friction %.2f: final void fraction %.4f" % (mu, sim.sample()["void_fraction"]))
