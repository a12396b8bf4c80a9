# script-version: 2
# gsdem Catalyst script: writes the particles (all point arrays of the output contract) and the
# walls as VTP files every N steps, with a .pvd collection of each kept up to date, so a long run
# keeps a sparse record without writing every step.
#
#   gsdem run SCENE --catalyst pipelines/catalyst/extract_vtp.py
#
# Settings (environment, read when the script is loaded):
#   GSDEM_CATALYST_EVERY   steps between extracts (default 100)
#   GSDEM_CATALYST_OUTPUT  folder of the extracts (default RUN_DIR/catalyst; gsdem sets
#                          GSDEM_RUN_DIR to the run directory before loading the script)
# Files: particles_SSSSSS.vtp and walls_SSSSSS.vtp (SSSSSS = solver step), particles.pvd and
# walls.pvd (time = simulated time) that ParaView opens as time series.
#
# The data is written with VTK's XML writer straight from the channel, in catalyst_execute:
# ParaView's VTP extractor (CreateExtractor("VTP", ...)) does the same through the proxy layer at
# about three times the cost per extract (bench/catalyst), and writes parallel .pvtp files.
import os

from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

EVERY = int(os.environ.get("GSDEM_CATALYST_EVERY", "100"))
OUT = os.environ.get("GSDEM_CATALYST_OUTPUT",
                     os.path.join(os.environ.get("GSDEM_RUN_DIR", "."), "catalyst"))

particles = TrivialProducer(registrationName="particles")
walls = TrivialProducer(registrationName="walls")

options = catalyst.Options()
# Steps between extracts cost a trigger check in C++ only: no Python call, no VTK data built.
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY

_series = {"particles": [], "walls": []}
_writer = vtkXMLPolyDataWriter()
_writer.SetDataModeToAppended()
_writer.EncodeAppendedDataOff()
_writer.SetCompressorTypeToNone()  # zlib would double the cost of an extract (bench/catalyst)


def _write_collection(name):
    path = os.path.join(OUT, name + ".pvd")
    tmp = os.path.join(OUT, "." + name + ".pvd.tmp")
    with open(tmp, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        for t, file in _series[name]:
            f.write('    <DataSet timestep="%r" part="0" file="%s"/>\n' % (t, file))
        f.write("  </Collection>\n</VTKFile>\n")
    os.replace(tmp, path)  # readers never see half a collection


def catalyst_initialize():
    os.makedirs(OUT, exist_ok=True)


def catalyst_execute(info):
    for producer, name in ((particles, "particles"), (walls, "walls")):
        data = producer.GetClientSideObject().GetOutputDataObject(0)
        file = "%s_%06d.vtp" % (name, info.timestep)
        _writer.SetFileName(os.path.join(OUT, file))
        _writer.SetInputData(data)
        if _writer.Write() != 1:
            raise RuntimeError("extract_vtp: cannot write " + os.path.join(OUT, file))
        _series[name].append((info.time, file))
        _write_collection(name)
    _writer.SetInputData(None)
