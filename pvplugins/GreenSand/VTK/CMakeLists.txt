set(classes
  vtkGreenSandCoordination
  vtkGreenSandLayers
  vtkGreenSandMoldHardness
  vtkGreenSandVoidFraction
  vtkGreenSandRunReader
  vtkLIGGGHTSDumpReader)

# The run reader checks a run's XML files as the solver does, with its one file (standard C++
# alone): compiled in, so the plugin links nothing of the solver.
vtk_module_add_module(GreenSandVTK
  CLASSES ${classes}
  SOURCES GreenSandRanks.cxx GreenSandSphereVoxels.cxx GreenSandUtilities.cxx ${PROJECT_SOURCE_DIR}/solver/input/xml_markup.cpp
  PRIVATE_HEADERS GreenSandRanks.h GreenSandSphereVoxels.h GreenSandUtilities.h)
vtk_module_include(GreenSandVTK PRIVATE ${PROJECT_SOURCE_DIR}/solver)

# The per-particle loops are OpenMP-parallel: VTK's SMP back-end in Debian's ParaView is
# "Sequential" by default, so vtkSMPTools alone would not use the second core.
if(OpenMP_CXX_FOUND)
  vtk_module_link(GreenSandVTK PRIVATE OpenMP::OpenMP_CXX)
endif()

paraview_add_server_manager_xmls(
  XMLS GreenSandFilters.xml GreenSandReaders.xml)
