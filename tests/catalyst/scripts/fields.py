# script-version: 2
# Test script: asks for the particles with the `radius` array only, every 500 steps, and prints
# the point arrays it receives.
from paraview.simple import *  # noqa: F401,F403
from paraview import catalyst

particles = TrivialProducer(registrationName="particles")
options = catalyst.Options()
options.GlobalTrigger = "TimeStep"
options.GlobalTrigger.Frequency = 500


def RequestDataDescription(datadescription):
    p = datadescription.GetInputDescriptionByName("particles")
    p.AddField("radius", 0)  # 0: vtkDataObject.POINT
    p.GenerateMeshOn()


def catalyst_execute(info):
    particles.UpdatePipeline(info.time)
    pd = particles.GetClientSideObject().GetOutputDataObject(0).GetPointData()
    names = sorted(pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays()))
    print("fields at step %d: %s points %d" % (info.timestep, ",".join(names),
          particles.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints()))
