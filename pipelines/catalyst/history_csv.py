# script-version: 2
# gsdem Catalyst script: appends the global state to a CSV every N steps (a light-weight in-situ
# reduction of a long run): time, step, phase, plate height, the three wall pressures and the
# global void fraction, as the solver computes them for history.csv (same names, same values).
#
#   gsdem run SCENE --catalyst pipelines/catalyst/history_csv.py
#
# Settings (environment, read when the script is loaded):
#   GSDEM_CATALYST_EVERY  steps between rows (default 100)
#   GSDEM_CATALYST_CSV    the file (default RUN_DIR/catalyst/history_insitu.csv)
# Only the small `walls` channel is requested (its field data carries the sample): the particle
# data is not built for this script. On several ranks (mpirun) every rank has the whole bed's
# sample and the first rank writes the file.
import csv
import os

from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst, servermanager

RANK = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()

EVERY = int(os.environ.get("GSDEM_CATALYST_EVERY", "100"))
PATH = os.environ.get("GSDEM_CATALYST_CSV",
                      os.path.join(os.environ.get("GSDEM_RUN_DIR", "."), "catalyst",
                                   "history_insitu.csv"))
COLUMNS = ["time_s", "step", "phase", "plate_z_m", "plate_pressure_Pa", "side_pressure_Pa",
           "bottom_pressure_Pa", "void_fraction"]

walls = TrivialProducer(registrationName="walls")

options = catalyst.Options()
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY

_file = None
_writer = None
_walls_source = None  # the producer's VTK object, looked up once (the look-up is half a row's cost)


def RequestDataDescription(datadescription):
    # Only the walls mesh (a few hundred points); the particles stay unbuilt.
    datadescription.GetInputDescriptionByName("walls").GenerateMeshOn()


def catalyst_initialize():
    global _file, _writer, _walls_source
    _walls_source = walls.GetClientSideObject()
    if RANK != 0:
        return
    folder = os.path.dirname(PATH)
    if folder:
        os.makedirs(folder, exist_ok=True)
    _file = open(PATH, "w", newline="")
    _writer = csv.writer(_file)
    _writer.writerow(COLUMNS)


def catalyst_execute(info):
    if RANK != 0:
        return
    # The producer holds this step's data already (no pipeline update needed: that costs more
    # than the row itself).
    fd = _walls_source.GetOutputDataObject(0).GetFieldData()

    def value(name):
        return fd.GetAbstractArray(name).GetValue(0)

    row = [repr(info.time), info.timestep, value("phase")]
    row += [repr(value(name)) for name in COLUMNS[3:]]
    _writer.writerow(row)
    _file.flush()  # a watcher (or a crash) sees every row written so far


def catalyst_finalize():
    if _file:
        _file.close()
