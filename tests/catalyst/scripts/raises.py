# script-version: 2
# Test script: fails at its first execution after step 0 (a script error during the run).
from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst

walls = TrivialProducer(registrationName="walls")
options = catalyst.Options()
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = 50


def catalyst_execute(info):
    if info.timestep > 0:
        raise RuntimeError("gsdem-test: deliberate failure at step %d" % info.timestep)
