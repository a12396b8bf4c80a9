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

_writer = vtkXMLPolyDataWriter()
_writer.SetDataModeToAppended()
_writer.EncodeAppendedDataOff()
_writer.SetCompressorTypeToNone()  # zlib would double the cost of an extract (bench/catalyst)


class _Collection:
    """A .pvd collection that grows by one entry per extract, in place: the new entry and the
    closing tags overwrite the old closing tags (a rewrite-and-rename costs ~1 ms per file on
    ext4, more than writing the walls; bench/catalyst). After each extract the file is whole."""

    TAIL = b"  </Collection>\n</VTKFile>\n"

    def __init__(self, path):
        self.file = open(path, "wb")
        self.file.write(b'<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                        b"  <Collection>\n")
        self.end = self.file.tell()  # where the next entry goes
        self.file.write(self.TAIL)
        self.file.flush()

    def add(self, time, file):
        entry = ('    <DataSet timestep="%r" part="0" file="%s"/>\n' % (time, file)).encode()
        self.file.seek(self.end)
        self.file.write(entry + self.TAIL)
        self.file.flush()
        self.end += len(entry)

    def close(self):
        self.file.close()


_channels = []  # (name, the producer's VTK object, its collection), set up in catalyst_initialize


def catalyst_initialize():
    os.makedirs(OUT, exist_ok=True)
    for producer, name in ((particles, "particles"), (walls, "walls")):
        # The producer's VTK object is looked up once: the look-up costs as much as a CSV row.
        _channels.append((name, producer.GetClientSideObject(),
                          _Collection(os.path.join(OUT, name + ".pvd"))))


def catalyst_execute(info):
    for name, source, collection in _channels:
        file = "%s_%06d.vtp" % (name, info.timestep)
        _writer.SetFileName(os.path.join(OUT, file))
        _writer.SetInputData(source.GetOutputDataObject(0))
        if _writer.Write() != 1:
            raise RuntimeError("extract_vtp: cannot write " + os.path.join(OUT, file))
        collection.add(info.time, file)
    _writer.SetInputData(None)


def catalyst_finalize():
    for _, _, collection in _channels:
        collection.close()
