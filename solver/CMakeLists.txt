# The DEM library (one file per concept, a folder per stage of the data's path) and the gsdem program:
#   scene/    what a run is: the scene file, sands and their size distribution, the effects
#   contact/  the contact pieces (normal law, damping, friction, rolling, cohesion), the per-pair
#             table and the SIMD lanes
#   step/     one time step: particles, neighbours, forces, integrator, walls, guards, simulation
#   output/   what a run leaves: VTP series, history.csv, the run directory, reading snapshots back
#   study/    many runs: the study file, running its runs as processes, their aggregates, calibration
add_library(gsdem_solver
  scene/psd.cpp scene/sand_presets.cpp scene/effects.cpp scene/yaml_reader.cpp scene/scene.cpp scene/scene_sand.cpp
  scene/scene_insertion.cpp scene/scene_phases.cpp scene/scene_patterns.cpp scene/surface_mesh.cpp
  contact/contact_damping.cpp contact/contact_table.cpp
  step/neighbours.cpp step/spatial_sort.cpp step/insertion.cpp step/forces.cpp step/integrator.cpp
  step/diagnostics.cpp step/guards.cpp step/time_step.cpp step/simulation.cpp step/walls.cpp step/mesh_wall.cpp
  output/output_vtk.cpp output/history_csv.cpp output/progress.cpp output/run_directory.cpp
  output/snapshot_reader.cpp output/checkpoint.cpp output/stop_signal.cpp
  study/study.cpp study/study_runner.cpp study/study_aggregate.cpp study/study_accuracy.cpp
  study/calibration.cpp)
add_library(gsdem::solver ALIAS gsdem_solver)
target_include_directories(gsdem_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gsdem_solver PUBLIC GSDEM_VERSION="${PROJECT_VERSION}")
# -fno-math-errno lets sqrt compile to one instruction in the contact kernel.
target_compile_options(gsdem_solver PRIVATE -Wall -Wextra -fno-math-errno)
# The build machine's instruction set (AVX, FMA): 1.2-1.4x in the contact kernel (bench/results.md).
# PUBLIC, so every target that includes the solver's Eigen code agrees on it.
if(GSDEM_NATIVE)
  target_compile_options(gsdem_solver PUBLIC -march=native)
endif()
target_link_libraries(gsdem_solver
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp nlohmann_json::nlohmann_json
         VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOGeometry VTK::IOLegacy VTK::FiltersCore
  PRIVATE ZLIB::ZLIB)

add_executable(gsdem cli.cpp)
target_link_libraries(gsdem PRIVATE gsdem::solver CLI11::CLI11)
install(TARGETS gsdem gsdem_solver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
