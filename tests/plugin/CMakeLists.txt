# Tests of the GreenSand plugin: C++ tests of each VTK class (failures point at the filter,
# not the proxy XML) and pvpython tests that load the built plugin (numbers first, images
# second). Added by tests/CMakeLists.txt when GSDEM_WITH_PLUGIN is on.
find_package(Catch2 REQUIRED)
include(Catch)
cmake_language(DEFER CALL gsdem_tests_one_thread)  # tests/CMakeLists.txt says why

set(work_dir "${CMAKE_CURRENT_BINARY_DIR}/work")
file(MAKE_DIRECTORY "${work_dir}")

add_executable(gsdem_plugin_tests
  catch_main.cpp
  test_coordination.cpp
  test_void_fraction.cpp
  test_layers.cpp
  test_mold_hardness.cpp
  test_readers.cpp)
target_link_libraries(gsdem_plugin_tests PRIVATE
  GreenSandVTK Catch2::Catch2
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML)
target_compile_definitions(gsdem_plugin_tests PRIVATE GSDEM_PLUGIN_TEST_DIR="${work_dir}")
catch_discover_tests(gsdem_plugin_tests TEST_PREFIX "plugin.cxx." PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)

# pvpython tests: the plugin's generated path is passed as the first argument.
find_program(GSDEM_PVPYTHON pvpython)
find_program(GSDEM_XVFB Xvfb)
if(GSDEM_PVPYTHON)
  set(plugin "$<TARGET_FILE:GreenSand>")
  add_test(NAME plugin.pv.filters
    COMMAND ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pv_filters.py ${plugin} ${work_dir}/pv_filters)
  add_test(NAME plugin.pv.readers
    COMMAND ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pv_readers.py ${plugin} ${work_dir}/pv_readers)
  add_test(NAME plugin.pv.void_profile
    COMMAND ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pv_pipelines.py ${plugin}
            ${work_dir}/pv_pipelines ${PROJECT_SOURCE_DIR}/pipelines)
  # A real solver run of examples/tiny-squeeze.yaml (skipped, exit 77, without the solver).
  add_test(NAME plugin.pv.solver_run
    COMMAND ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pv_solver_run.py ${plugin}
            ${work_dir}/pv_solver_run "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/gsdem"
            ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml)
  set_tests_properties(plugin.pv.solver_run PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  if(GSDEM_XVFB)
    # Rendering needs an X server: with_xvfb.sh starts an Xvfb of its own and waits until it is
    # up; it searches displays from 151, away from the default 99 of xvfb-run users.
    set(with_xvfb "${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh")
    add_test(NAME plugin.pv.render_layers
      COMMAND ${with_xvfb} 151 ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pv_render.py
              ${plugin} ${work_dir}/pv_render ${PROJECT_SOURCE_DIR}/pipelines/render_layers.py)
    # A run shown with ParaView's defaults: spheres by layer, a side view, the compaction chart.
    add_test(NAME plugin.pv.first_look
      COMMAND ${with_xvfb} 156 ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pv_first_look.py
              ${plugin} ${work_dir}/pv_first_look "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/gsdem"
              ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml)
    set_tests_properties(plugin.pv.first_look PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 PROCESSORS 2)  # --threads 2
    # A mold around a pattern: the coarse step squeeze, its walls, hardness map and picture.
    add_test(NAME plugin.pv.molds
      COMMAND ${with_xvfb} 166 ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pv_molds.py
              ${plugin} ${work_dir}/pv_molds "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/gsdem"
              ${PROJECT_SOURCE_DIR}/examples/pattern-step.yaml ${PROJECT_SOURCE_DIR}/pipelines)
    set_tests_properties(plugin.pv.molds PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 PROCESSORS 2)  # --threads 2
    # The GUI itself: PV_PLUGIN_PATH auto-loads the plugin; the script leaves a marker file.
    find_program(GSDEM_PARAVIEW paraview)
    if(GSDEM_PARAVIEW)
      set(marker "${work_dir}/gui_load.ok")
      add_test(NAME plugin.gui.load
        COMMAND sh -c "rm -f '${marker}' && '${with_xvfb}' 161 '${GSDEM_PARAVIEW}' --script='${CMAKE_CURRENT_SOURCE_DIR}/gui_load.py' --exit && test -f '${marker}'")
      set_tests_properties(plugin.gui.load PROPERTIES TIMEOUT 300 ENVIRONMENT
        "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:GreenSand>;GSDEM_TEST_DIR=${work_dir}/gui_load;GSDEM_GUI_MARKER=${marker};GSDEM_TEST_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/gui_load.py")
    endif()
  endif()
endif()

