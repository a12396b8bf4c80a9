# script-version: 2
# gsdem Catalyst script: Catalyst Live, so that the ParaView GUI can attach to a running simulation
# and show its particles and walls as they are computed (and pause it). How to try it:
#
#   1. paraview                      (the GUI; Catalyst > Connect..., port 22222, OK; then
#                                     Catalyst > Pause Simulation if you want to stop it at once)
#   2. gsdem run examples/squeeze-650.yaml --catalyst pipelines/catalyst/live.py
#   3. In the Pipeline Browser, click the eye next to `particles` / `walls` under catalyst:
#      the data is sent to the GUI at every Live update. Colour by `layer`, representation
#      Point Gaussian, shader Sphere, scale array `radius` for true-size spheres.
#
# When no GUI is listening the script costs one failed connection attempt per update and the
# run goes on. CTest checks both: catalyst.live attaches a pvpython client the way the GUI does
# (paraview.live: connect, take `particles` at each update, pause, go on), catalyst.live_no_gui
# runs with nobody listening. The GUI itself needs an interactive session.
# Settings (environment, read when the script is loaded):
#   GSDEM_CATALYST_LIVE_URL   host:port of the GUI (default localhost:22222)
#   GSDEM_CATALYST_EVERY      steps between Live updates (default 100)
import os

from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst

EVERY = int(os.environ.get("GSDEM_CATALYST_EVERY", "100"))

particles = TrivialProducer(registrationName="particles")
walls = TrivialProducer(registrationName="walls")

options = catalyst.Options()
options.EnableCatalystLive = 1
options.CatalystLiveURL = os.environ.get("GSDEM_CATALYST_LIVE_URL", "localhost:22222")
options.CatalystLiveTrigger = "TimeStep"
options.CatalystLiveTrigger.Frequency = EVERY
