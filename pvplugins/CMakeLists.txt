# The GreenSand ParaView plugin (readers and filters for gsdem and LIGGGHTS/LAMMPS results).
# Built with ParaView's own plugin machinery so the result loads in the Debian paraview/pvpython.
find_package(OpenMP COMPONENTS CXX)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/GreenSand/paraview.plugin"
  PROVIDES_PLUGINS gsdem_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

# Plugins land in build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so, the layout
# PV_PLUGIN_PATH and Tools > Manage Plugins expect.
paraview_plugin_build(
  PLUGINS ${gsdem_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME "gsdem.paraview.plugins.xml"
  TARGET gsdem_paraview_plugins)

# The filter benchmark lives in bench/plugin but needs the module target defined here.
if(EXISTS "${PROJECT_SOURCE_DIR}/bench/plugin/CMakeLists.txt" AND NOT TARGET gsdem_bench_filters)
  add_subdirectory("${PROJECT_SOURCE_DIR}/bench/plugin" "${CMAKE_BINARY_DIR}/bench/plugin")
endif()
