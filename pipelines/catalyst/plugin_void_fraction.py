# script-version: 2
# gsdem Catalyst script that uses the GreenSand plugin's filters in situ: every N steps the
# plugin's Void Fraction filter (the flask below the plate, by the spheres' exact volumes) and its
# Coordination Number filter run on the live particles, and one CSV row is appended: time, step,
# the plugin's void fraction and mean coordination beside the solver's own global void fraction.
#
#   GSDEM_PLUGIN=build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so \
#     gsdem run SCENE --catalyst pipelines/catalyst/plugin_void_fraction.py
#
# Any plugin loads this way inside a Catalyst script: LoadPlugin(path, ns=globals()) before its
# filters are used. Settings (environment, read when the script is loaded):
#   GSDEM_PLUGIN            path of GreenSand.so (else PV_PLUGIN_PATH and LoadDistributedPlugin)
#   GSDEM_CATALYST_EVERY    steps between rows (default 1000)
#   GSDEM_CATALYST_CSV      the file (default RUN_DIR/catalyst/plugin_void_fraction.csv)
# On several ranks (mpirun) each rank gives its column's elements: the filters sum over the ranks
# (and find the contacts across the columns' faces), and the first rank writes the rows.
import csv
import os

from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst, servermanager

FIRST_RANK = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId() == 0

EVERY = int(os.environ.get("GSDEM_CATALYST_EVERY", "1000"))
PATH = os.environ.get("GSDEM_CATALYST_CSV",
                      os.path.join(os.environ.get("GSDEM_RUN_DIR", "."), "catalyst",
                                   "plugin_void_fraction.csv"))

plugin = os.environ.get("GSDEM_PLUGIN")
if plugin:
    LoadPlugin(plugin, ns=globals())
else:
    LoadDistributedPlugin("GreenSand", ns=globals())

particles = TrivialProducer(registrationName="particles")
walls = TrivialProducer(registrationName="walls")
void_fraction = VoidFraction(registrationName="void_fraction", Input=particles, Walls=walls)
void_fraction.ComputeVoxels = 0
coordination = CoordinationNumber(registrationName="coordination", Input=particles)

options = catalyst.Options()
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY

_file = None
_writer = None


def catalyst_initialize():
    global _file, _writer
    if not FIRST_RANK:
        return
    folder = os.path.dirname(PATH)
    if folder:
        os.makedirs(folder, exist_ok=True)
    _file = open(PATH, "w", newline="")
    _writer = csv.writer(_file)
    _writer.writerow(["time_s", "step", "plugin_void_fraction", "plugin_mean_coordination",
                      "solver_void_fraction"])


def catalyst_execute(info):
    # Built-in session (Catalyst in the solver's process): the filters' outputs are read directly.
    # Every rank runs them (their sums are over the ranks); the table is the first rank's.
    for source in (void_fraction, coordination, walls):
        source.UpdatePipeline(info.time)
    if not FIRST_RANK:
        return
    table = void_fraction.GetClientSideObject().GetOutputDataObject(0)
    vf = table.GetColumnByName("void_fraction").GetValue(0)
    c = coordination.GetClientSideObject().GetOutputDataObject(0)
    mean_c = c.GetFieldData().GetArray("mean_coordination").GetValue(0)
    fd = walls.GetClientSideObject().GetOutputDataObject(0).GetFieldData()
    _writer.writerow([repr(info.time), info.timestep, repr(vf), repr(mean_c),
                      repr(fd.GetArray("void_fraction").GetValue(0))])
    _file.flush()


def catalyst_finalize():
    if _file:
        _file.close()
