"""gsdem in pvpython: the module imported beside ParaView (one VTK in the process), a short run
stepped from it, and its state handed to ParaView as a vtkPolyData of ParaView's own VTK
(gsdem.to_vtk), shown through a TrivialProducer.

    PYTHONPATH=build/python pvpython tests/python/pvpython_gsdem.py examples/tiny-squeeze.yaml
"""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403  (ParaView's VTK first)

import gsdem

sim = gsdem.Simulation(gsdem.Scene.load(sys.argv[1]), threads=1)
sim.advance(steps=200)
bed = gsdem.to_vtk(sim)
assert bed.GetNumberOfPoints() == sim.elements == 300, bed.GetNumberOfPoints()
assert np.allclose(bed.GetBounds()[4:], [sim.positions[:, 2].min(), sim.positions[:, 2].max()])
# The same class as ParaView's own data objects: one VTK in the process.
producer = TrivialProducer()
producer.GetClientSideObject().SetOutput(bed)
producer.UpdatePipeline()
assert producer.GetDataInformation().GetNumberOfPoints() == 300
assert type(bed) is type(servermanager.Fetch(producer)), (type(bed), type(servermanager.Fetch(producer)))
print("PASS: gsdem in pvpython, %d steps, %d points handed to ParaView" % (sim.steps, bed.GetNumberOfPoints()))
