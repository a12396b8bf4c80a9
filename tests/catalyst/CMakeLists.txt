# Catalyst tests: a short squeeze (tiny-squeeze cut to 1562 steps) run with each script of
# pipelines/catalyst, products checked against the solver's own output (test_catalyst.py).
cmake_language(DEFER CALL gsdem_tests_one_thread)  # tests/CMakeLists.txt says why
find_program(GSDEM_PVPYTHON pvpython)
find_program(GSDEM_XVFB_RUN xvfb-run)
if(NOT GSDEM_PVPYTHON)
  message(WARNING "pvpython not found: Catalyst tests skipped")
  return()
endif()

set(catalyst_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${catalyst_work})
set(catalyst_env "GSDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};GSDEM_BIN=$<TARGET_FILE:gsdem>")
set(driver ${CMAKE_CURRENT_SOURCE_DIR}/test_catalyst.py)

foreach(case extract csv cadence same_as_vtp write_vtp script_error syntax_error import_error asks_nothing live live_no_gui fields)
  add_test(NAME catalyst.${case} COMMAND ${GSDEM_PVPYTHON} ${driver} ${case} ${catalyst_work})
  set_tests_properties(catalyst.${case} PROPERTIES ENVIRONMENT "${catalyst_env}"
    PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 300)
endforeach()

# The in-situ render needs an X server. -noreset: ParaView opens and closes a first X connection
# before its render window's, which a resetting Xvfb can drop (tests/plugin/with_xvfb.sh);
# displays from 171 up, apart from the plugin tests' 151 and 161.
if(GSDEM_XVFB_RUN)
  add_test(NAME catalyst.render
    COMMAND ${GSDEM_XVFB_RUN} -a -n 171 -s "-screen 0 1280x1024x24 -noreset"
            ${GSDEM_PVPYTHON} ${driver} render ${catalyst_work})
  set_tests_properties(catalyst.render PROPERTIES ENVIRONMENT "${catalyst_env}"
    PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 300)
else()
  message(WARNING "xvfb-run not found: the Catalyst render test is skipped")
endif()

# The scripts on 2 ranks (mpirun), as CTest label mpi.
if(GSDEM_WITH_MPI)
  list(JOIN mpirun " " mpirun_line)  # tests/CMakeLists.txt's launcher and options
  set(ranks_env "${catalyst_env};GSDEM_MPIRUN=${mpirun_line}")
  if(TARGET GreenSand)
    set(ranks_env "${ranks_env};GSDEM_PLUGIN=$<TARGET_FILE:GreenSand>")
  endif()
  add_test(NAME mpi.catalyst_ranks COMMAND ${GSDEM_PVPYTHON} ${driver} ranks ${catalyst_work})
  set_tests_properties(mpi.catalyst_ranks PROPERTIES ENVIRONMENT "${ranks_env}" LABELS mpi PROCESSORS 2
    PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 300)
  if(GSDEM_XVFB_RUN)  # the in-situ render on 2 ranks against one process's
    add_test(NAME mpi.catalyst_render_ranks
      COMMAND ${GSDEM_XVFB_RUN} -a -n 191 -s "-screen 0 1280x1024x24 -noreset"
              ${GSDEM_PVPYTHON} ${driver} ranks_render ${catalyst_work})
    set_tests_properties(mpi.catalyst_render_ranks PROPERTIES ENVIRONMENT "${ranks_env}" LABELS mpi PROCESSORS 2
      PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 300)
  endif()
endif()

# The plugin's filters inside a Catalyst script, when the plugin is part of this build.
if(TARGET GreenSand)
  add_test(NAME catalyst.plugin COMMAND ${GSDEM_PVPYTHON} ${driver} plugin ${catalyst_work})
  set_tests_properties(catalyst.plugin PROPERTIES
    ENVIRONMENT "${catalyst_env};GSDEM_PLUGIN=$<TARGET_FILE:GreenSand>"
    PASS_REGULAR_EXPRESSION "\nPASS" FAIL_REGULAR_EXPRESSION "FAIL:" TIMEOUT 300)
endif()
