# script-version: 2
# gsdem Catalyst script: writes the particles (all point arrays of the output contract) as a VTP
# extract every N steps, so a long run keeps a sparse record without writing every step.
#
#   gsdem run SCENE --catalyst pipelines/catalyst/extract_vtp.py
#
# Settings (environment, read when the script is loaded):
#   GSDEM_CATALYST_EVERY   steps between extracts (default 100)
#   GSDEM_CATALYST_OUTPUT  folder of the extracts (default RUN_DIR/catalyst; gsdem sets
#                          GSDEM_RUN_DIR to the run directory before loading the script)
# Files: particles_SSSSSS.pvtp and walls_SSSSSS.pvtp (SSSSSS = solver step), each a one-piece
# parallel VTP (ParaView is built with MPI) whose piece is in the folder of the same name.
import os

from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst

EVERY = int(os.environ.get("GSDEM_CATALYST_EVERY", "100"))
OUT = os.environ.get("GSDEM_CATALYST_OUTPUT",
                     os.path.join(os.environ.get("GSDEM_RUN_DIR", "."), "catalyst"))

particles = TrivialProducer(registrationName="particles")
walls = TrivialProducer(registrationName="walls")

for source, name in ((particles, "particles"), (walls, "walls")):
    extract = CreateExtractor("VTP", source, registrationName=name + "_vtp")
    extract.Trigger = "TimeStep"
    extract.Trigger.Frequency = EVERY
    extract.Writer.FileName = name + "_{timestep:06d}.pvtp"

options = catalyst.Options()
options.ExtractsOutputDirectory = OUT
# Steps between extracts cost a trigger check in C++ only: no Python call, no VTK data built.
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = EVERY
