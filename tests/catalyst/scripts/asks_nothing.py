# script-version: 2
# A script that asks for nothing during the run (its only extract is due at step 0 and then never
# within a run): the per-step cost of Catalyst itself. Used by bench/catalyst and the tests.
from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst

walls = TrivialProducer(registrationName="walls")
options = catalyst.Options()
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = 1000000000


def catalyst_execute(info):
    print("asks_nothing: executed at step", info.timestep)
