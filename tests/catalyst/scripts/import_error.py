# script-version: 2
# Test script: compiles, but fails when Catalyst imports it.
from paraview import catalyst
import gsdem_no_such_module  # noqa: F401
