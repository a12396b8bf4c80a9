cmake_minimum_required(VERSION 3.20)
# C as well as CXX: ParaView's HDF5 lookup compiles C (docs/architecture.md, build facts).
project(gsdem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Shared libraries, or paraview_add_plugin produces a static archive (docs/architecture.md).
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# cmake --install build --prefix PREFIX: PREFIX/bin/gsdem finds its libraries in PREFIX/lib.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# ccache when there (scripts/setup.sh installs it), its cache in the build tree: the core-alone
# test's second build of the core (tests/core_alone.sh, GSDEM_CCACHE_DIR = this one's) then takes
# the objects this build compiled instead of compiling them again.
find_program(GSDEM_CCACHE ccache)
set(GSDEM_CCACHE_DIR ${CMAKE_BINARY_DIR}/ccache CACHE PATH "ccache's cache for this build")
if(GSDEM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_DIR=${GSDEM_CCACHE_DIR} ${GSDEM_CCACHE})
endif()

# ParaView brings its bundled VTK (VTK:: targets); do not mix with libvtk9-dev.
find_package(ParaView QUIET)
# The core library (scene, contact, step) needs no VTK; the stages above it (reading surfaces and
# packings, writing the run, studies, the program) do. OFF builds the core and its tests alone.
option(GSDEM_WITH_VTK "Build the input and output stages, studies and the gsdem program (needs ParaView's VTK)" ON)
if(GSDEM_WITH_VTK AND NOT ParaView_FOUND)
  message(FATAL_ERROR "gsdem needs ParaView's VTK for its VTP output: run scripts/setup.sh "
                      "(or configure with -DGSDEM_WITH_VTK=OFF for the core library and its tests alone)")
endif()
if(GSDEM_WITH_VTK)
  set(gsdem_paraview_parts ON)
else()
  set(gsdem_paraview_parts OFF)
endif()
option(GSDEM_WITH_CATALYST "Build the ParaView Catalyst adaptor" ${gsdem_paraview_parts})
option(GSDEM_WITH_PLUGIN "Build the GreenSand ParaView plugin" ${gsdem_paraview_parts})
if(NOT GSDEM_WITH_VTK AND (GSDEM_WITH_CATALYST OR GSDEM_WITH_PLUGIN))
  message(FATAL_ERROR "GSDEM_WITH_CATALYST and GSDEM_WITH_PLUGIN need GSDEM_WITH_VTK=ON")
endif()
option(GSDEM_BUILD_TESTS "Build the test suite" ON)
option(GSDEM_NATIVE "Compile the solver for this machine's CPU (-march=native); OFF for binaries that run elsewhere" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
# The OpenMP runtime the solver runs on: LLVM's (Debian's libomp-dev) where it is installed, which
# implements GCC's OpenMP interface too. GCC's own libgomp wakes the team through the kernel at
# every region's start and barrier, even when every thread is spinning: three system calls a step
# on two threads, which cost squeeze-942 a tenth of its time on this VM (docs/performance.md).
# Without libomp, libgomp (the same results bit for bit: the threads' shares are the solver's).
file(GLOB gsdem_llvm_lib_dirs /usr/lib/llvm-*/lib)
find_library(GSDEM_LLVM_OPENMP NAMES omp HINTS ${gsdem_llvm_lib_dirs})
add_library(gsdem_openmp INTERFACE)
if(GSDEM_LLVM_OPENMP AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(STATUS "OpenMP runtime: ${GSDEM_LLVM_OPENMP}")
  target_compile_options(gsdem_openmp INTERFACE ${OpenMP_CXX_FLAGS})
  target_link_libraries(gsdem_openmp INTERFACE ${GSDEM_LLVM_OPENMP} Threads::Threads)
else()
  target_link_libraries(gsdem_openmp INTERFACE OpenMP::OpenMP_CXX)
endif()
# MPI (Open MPI, scripts/setup.sh): the ranks of a run on several machines (solver/parallel/).
# Without it gsdem is the one-process program; with it too, unless started by mpirun.
find_package(MPI COMPONENTS C)
option(GSDEM_WITH_MPI "Build the solver's MPI communication (mpirun -np R gsdem ...)" ${MPI_C_FOUND})
if(GSDEM_WITH_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "GSDEM_WITH_MPI needs MPI: run scripts/setup.sh (or configure with -DGSDEM_WITH_MPI=OFF)")
endif()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
if(GSDEM_WITH_VTK)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(ZLIB REQUIRED)
endif()

add_subdirectory(solver)
if(GSDEM_WITH_PLUGIN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pvplugins/CMakeLists.txt)
  add_subdirectory(pvplugins)
endif()
if(GSDEM_WITH_CATALYST AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/catalyst/CMakeLists.txt)
  add_subdirectory(catalyst)
endif()
option(GSDEM_WITH_PYTHON "Build the Python module (import gsdem; needs pybind11)" ${gsdem_paraview_parts})
if(GSDEM_WITH_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

# The pipelines (pvpython) and the example scenes and studies, beside the program.
if(GSDEM_WITH_VTK)
  install(DIRECTORY pipelines examples DESTINATION ${CMAKE_INSTALL_DATADIR}/gsdem PATTERN "__pycache__" EXCLUDE)
endif()

if(GSDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
