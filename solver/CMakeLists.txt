# The DEM library (one file per concept) and the gsdem program.
add_library(gsdem_solver
  psd.cpp sand_presets.cpp effects.cpp contact_damping.cpp contact_table.cpp neighbours.cpp
  forces.cpp spatial_sort.cpp snapshot_reader.cpp integrator.cpp insertion.cpp diagnostics.cpp guards.cpp scene.cpp simulation.cpp
  output_vtk.cpp history_csv.cpp progress.cpp run_directory.cpp)
add_library(gsdem::solver ALIAS gsdem_solver)
target_include_directories(gsdem_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gsdem_solver PRIVATE GSDEM_VERSION="${PROJECT_VERSION}")
# -fno-math-errno lets sqrt compile to one instruction in the contact kernel.
target_compile_options(gsdem_solver PRIVATE -Wall -Wextra -fno-math-errno)
# The build machine's instruction set (AVX, FMA): 1.2-1.4x in the contact kernel (bench/results.md).
# PUBLIC, so every target that includes the solver's Eigen code agrees on it.
if(GSDEM_NATIVE)
  target_compile_options(gsdem_solver PUBLIC -march=native)
endif()
target_link_libraries(gsdem_solver
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp nlohmann_json::nlohmann_json
         VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

add_executable(gsdem cli.cpp)
target_link_libraries(gsdem PRIVATE gsdem::solver CLI11::CLI11)
