set(classes
  vtkGreenSandCoordination
  vtkGreenSandLayers
  vtkGreenSandMoldHardness
  vtkGreenSandVoidFraction
  vtkGreenSandRunReader
  vtkLIGGGHTSDumpReader)

vtk_module_add_module(GreenSandVTK
  CLASSES ${classes}
  SOURCES GreenSandSphereVoxels.cxx GreenSandUtilities.cxx
  PRIVATE_HEADERS GreenSandSphereVoxels.h GreenSandUtilities.h)

# The per-particle loops are OpenMP-parallel: VTK's SMP back-end in Debian's ParaView is
# "Sequential" by default, so vtkSMPTools alone would not use the second core.
if(OpenMP_CXX_FOUND)
  vtk_module_link(GreenSandVTK PRIVATE OpenMP::OpenMP_CXX)
endif()

paraview_add_server_manager_xmls(
  XMLS GreenSandFilters.xml GreenSandReaders.xml)
