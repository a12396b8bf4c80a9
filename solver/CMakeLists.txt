# The DEM library in stages, one library each, every stage using only those before it (one file per
# concept, a folder per stage of the data's path; docs/architecture.md):
#   gsdem_core   what a run is and how it steps, without VTK (Eigen, yaml-cpp, OpenMP):
#     scene/     the scene file, sands and their size distribution, the effects, the flask
#     contact/   the contact pieces (normal law, damping, friction, rolling, cohesion), the per-pair
#                table and the SIMD lanes
#     step/      one time step: particles, neighbours, forces, integrator, walls, guards, phases, simulation
#     parallel/  a run on several ranks: the flask's columns, one per rank, their ghosts, and the
#                communicator the ranks exchange them through (MPI, when built with it)
#   gsdem_io     what a run reads and leaves, with VTK:
#     input/     surface files (a pattern's STL), a saved packing to start from
#     output/    VTP series, history.csv, the run directory, checkpoints and continuing from them
#   gsdem_study  many runs: the study file, running its runs as processes, their aggregates, calibration
#   gsdem        the program (cli.cpp)
add_library(gsdem_core
  scene/psd.cpp scene/sand_presets.cpp scene/effects.cpp scene/yaml_reader.cpp scene/scene.cpp scene/scene_sand.cpp
  scene/scene_insertion.cpp scene/scene_phases.cpp scene/scene_patterns.cpp scene/surface_mesh.cpp scene/flask.cpp
  scene/integration_scheme.cpp
  contact/contact_damping.cpp contact/contact_table.cpp
  step/neighbours.cpp step/spatial_sort.cpp step/insertion.cpp step/forces.cpp step/integrator.cpp
  step/diagnostics.cpp step/guards.cpp step/time_step.cpp step/simulation.cpp step/run_estimate.cpp step/phases.cpp step/walls.cpp
  step/mesh_wall.cpp step/wall_candidates.cpp
  parallel/columns.cpp parallel/communicator.cpp parallel/migration.cpp parallel/ghosts.cpp
  parallel/column_exchange.cpp)
add_library(gsdem::core ALIAS gsdem_core)
target_include_directories(gsdem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gsdem_core PUBLIC GSDEM_VERSION="${PROJECT_VERSION}")
# -fno-math-errno lets sqrt compile to one instruction in the contact kernel.
set(gsdem_warnings -Wall -Wextra -fno-math-errno)
target_compile_options(gsdem_core PRIVATE ${gsdem_warnings})
# The build machine's instruction set (AVX, FMA): 1.2-1.4x in the contact kernel (bench/results.md).
# PUBLIC, so every target that includes the solver's Eigen code agrees on it.
if(GSDEM_NATIVE)
  target_compile_options(gsdem_core PUBLIC -march=native)
endif()
target_link_libraries(gsdem_core PUBLIC Eigen3::Eigen gsdem_openmp yaml-cpp)
if(GSDEM_WITH_MPI)
  # Only the communicator calls MPI (parallel/communicator.cpp): nothing else sees its headers.
  set_property(SOURCE parallel/communicator.cpp APPEND PROPERTY COMPILE_DEFINITIONS GSDEM_MPI)
  target_link_libraries(gsdem_core PRIVATE MPI::MPI_C)
endif()
install(TARGETS gsdem_core LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The stages above the core need VTK (ParaView's); without it only the core and its tests build.
if(NOT GSDEM_WITH_VTK)
  return()
endif()

add_library(gsdem_io
  input/surface_file.cpp input/snapshot_reader.cpp input/xml_markup.cpp
  output/output_vtk.cpp output/history_csv.cpp output/progress.cpp output/run_directory.cpp
  output/checkpoint.cpp output/restart.cpp output/stop_signal.cpp output/vtk_messages.cpp)
add_library(gsdem::io ALIAS gsdem_io)
target_compile_options(gsdem_io PRIVATE ${gsdem_warnings})
target_link_libraries(gsdem_io
  PUBLIC gsdem::core nlohmann_json::nlohmann_json
         VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOParallelXML VTK::IOGeometry VTK::IOLegacy
         VTK::FiltersCore
  PRIVATE ZLIB::ZLIB)

add_library(gsdem_study
  study/study.cpp study/study_runner.cpp study/study_slurm.cpp study/study_aggregate.cpp study/study_accuracy.cpp
  study/calibration.cpp)
add_library(gsdem::study ALIAS gsdem_study)
target_compile_options(gsdem_study PRIVATE ${gsdem_warnings})
target_link_libraries(gsdem_study PUBLIC gsdem::io)

add_executable(gsdem cli.cpp)
target_link_libraries(gsdem PRIVATE gsdem::study CLI11::CLI11)
install(TARGETS gsdem gsdem_io gsdem_study RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
