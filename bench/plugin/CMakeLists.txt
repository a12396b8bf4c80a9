# Filter benchmark of the GreenSand plugin (not a test: timings are recorded, never asserted).
#   cmake --build build --target gsdem_bench_filters
#   build/bin/gsdem_bench_filters bench/plugin/results.md
add_executable(gsdem_bench_filters bench_filters.cpp)
target_link_libraries(gsdem_bench_filters PRIVATE
  GreenSandVTK VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(gsdem_bench_filters PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_definitions(gsdem_bench_filters PRIVATE GSDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
