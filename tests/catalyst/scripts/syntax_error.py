# script-version: 2
# Test script: does not compile.
from paraview import catalyst
def catalyst_execute(info)
    pass
