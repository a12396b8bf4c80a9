"""gsdem in pvpython: the module imported beside ParaView (one VTK in the process), a short run
stepped from it, and its positions handed to a vtkPolyData of ParaView's own VTK.

    PYTHONPATH=build/python pvpython tests/python/pvpython_gsdem.py examples/tiny-squeeze.yaml
"""
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403  (ParaView's VTK first)
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

import gsdem

sim = gsdem.Simulation(gsdem.Scene.load(sys.argv[1]), threads=1)
sim.advance(steps=200)
points = vtkPoints()
points.SetData(numpy_to_vtk(np.ascontiguousarray(sim.positions), deep=True))
bed = vtkPolyData()
bed.SetPoints(points)
assert bed.GetNumberOfPoints() == sim.elements == 300, bed.GetNumberOfPoints()
assert np.allclose(bed.GetBounds()[4:], [sim.positions[:, 2].min(), sim.positions[:, 2].max()])
print("PASS: gsdem in pvpython, %d steps, %d points" % (sim.steps, bed.GetNumberOfPoints()))
