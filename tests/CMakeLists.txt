find_package(Catch2 REQUIRED)
include(Catch)

# One test file per solver source file, in the folder that mirrors solver/
# (tests/contact/test_contact_hcss.cpp for solver/contact/contact_hcss.hpp), plus whole-run physics
# tests (contact/test_impact.cpp, step/test_energy.cpp). One test program per stage: the core's
# (scene, contact, step) builds without VTK; with it, its main reads the patterns' surface files, and
# the cases that need them (tag [surface_file]) run too.
function(gsdem_test_program name)
  list(TRANSFORM ARGN PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE dirs)
  list(TRANSFORM dirs APPEND /test_*.cpp OUTPUT_VARIABLE globs)
  file(GLOB sources CONFIGURE_DEPENDS ${globs})
  add_executable(${name} catch_main.cpp ${sources})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE gsdem::core Catch2::Catch2)
  if(GSDEM_WITH_VTK)
    target_link_libraries(${name} PRIVATE gsdem::study)
    target_compile_definitions(${name} PRIVATE GSDEM_TESTS_READ_SURFACE_FILES)
  endif()
endfunction()
gsdem_test_program(gsdem_core_tests scene contact step parallel)
if(GSDEM_WITH_VTK)
  gsdem_test_program(gsdem_tests input output study)
  set(test_programs gsdem_core_tests gsdem_tests)
  set(core_spec "")
else()
  set(test_programs gsdem_core_tests)
  set(core_spec "~[surface_file]")
endif()

# Tests run in their own folder under the build tree (they write small files).
set(test_work_dir ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${test_work_dir})

# One thread per test unless it asks for more (--threads, omp_set_num_threads: the cases that
# compare thread counts, which also say PROCESSORS). `ctest -j2` runs two tests at once on two
# cores: a run's threads meet several times per step, and beside another test each meeting waits for
# a time slice the other holds (a two-thread squeeze ran 4x slower beside one busy process, 13x
# beside ctest's other tests). Deferred to the end of each test folder, so that it sees every test.
function(gsdem_tests_one_thread)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t ${tests})
    get_test_property(${t} ENVIRONMENT env)
    if(NOT env MATCHES "OMP_NUM_THREADS=")
      set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT OMP_NUM_THREADS=1)
    endif()
  endforeach()
endfunction()
cmake_language(DEFER CALL gsdem_tests_one_thread)
set(test_env "GSDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}" OMP_NUM_THREADS=1)
if(GSDEM_WITH_VTK)
  list(APPEND test_env "GSDEM_BIN=$<TARGET_FILE:gsdem>")
endif()
foreach(program ${test_programs})
  set(spec "")
  if(program STREQUAL gsdem_core_tests)
    set(spec "${core_spec}")
  endif()
  catch_discover_tests(${program} TEST_SPEC "~[hard]${spec}" WORKING_DIRECTORY ${test_work_dir}
    PROPERTIES ENVIRONMENT "${test_env}")
  # The hard cases (Catch tag [hard]): core-reaching impacts, unequal pairs, runs that must stay
  # stable. Part of every `ctest`; alone: `ctest --test-dir build -L hard`.
  catch_discover_tests(${program} TEST_SPEC "[hard]${spec}" TEST_PREFIX "hard: " WORKING_DIRECTORY ${test_work_dir}
    PROPERTIES LABELS hard ENVIRONMENT "${test_env}")
endforeach()

# The collective cases (Catch tag [mpi]: the communicator, the migration, the ghosts) on 2, 3 and 4
# ranks; on one rank they run with the others above. Alone: ctest --test-dir build -L mpi.
# Every test under mpirun says its ranks as PROCESSORS, so that ctest runs it with nothing beside
# it: a waiting rank polls, and four ranks on two cores beside one busy process took 35x as long.
if(GSDEM_WITH_MPI)
  set(mpirun ${MPIEXEC_EXECUTABLE} --oversubscribe)
  execute_process(COMMAND id -u OUTPUT_VARIABLE gsdem_uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(gsdem_uid STREQUAL "0")
    list(APPEND mpirun --allow-run-as-root)  # CI builds as root; Open MPI refuses it otherwise
  endif()
  foreach(ranks 2 3 4)
    add_test(NAME mpi.core_tests.${ranks}_ranks COMMAND ${mpirun} -np ${ranks} $<TARGET_FILE:gsdem_core_tests> [mpi]
             WORKING_DIRECTORY ${test_work_dir})
    set_tests_properties(mpi.core_tests.${ranks}_ranks PROPERTIES LABELS mpi TIMEOUT 120 ENVIRONMENT OMP_NUM_THREADS=1
                         PROCESSORS ${ranks})
  endforeach()
endif()

# Every #include runs down the stages, never up (solver/CMakeLists.txt, docs/architecture.md).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME architecture.stages COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_stages.py
           ${PROJECT_SOURCE_DIR})
endif()

# Without VTK: the core's tests alone.
if(NOT GSDEM_WITH_VTK)
  return()
endif()

# And the other way round: the core and its tests built and passed in a tree of their own with
# ParaView hidden from CMake (docs/architecture.md; a few minutes).
add_test(NAME core.alone COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/core_alone.sh ${PROJECT_SOURCE_DIR}
         ${CMAKE_BINARY_DIR}/core-alone)
set_tests_properties(core.alone PROPERTIES LABELS core_alone TIMEOUT 1800)

# The study figures (pipelines/figures/, matplotlib in pvpython) on a tiny study.
find_program(GSDEM_PVPYTHON pvpython)
if(GSDEM_PVPYTHON)
  set(fig8_plugin "")
  if(GSDEM_WITH_PLUGIN)
    set(fig8_plugin $<TARGET_FILE:GreenSand>)
  endif()
  add_test(NAME figures.study COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/figures/test_study_figures.sh $<TARGET_FILE:gsdem>
    ${GSDEM_PVPYTHON} ${fig8_plugin})
  # Each pipeline's --help says what it does in whole sentences: its docstring's first paragraph.
  foreach(pipeline compaction_chart mold_hardness render_layers void_profile)
    add_test(NAME pipelines.help_${pipeline} COMMAND ${GSDEM_PVPYTHON} ${PROJECT_SOURCE_DIR}/pipelines/${pipeline}.py --help)
    set_tests_properties(pipelines.help_${pipeline} PROPERTIES PASS_REGULAR_EXPRESSION "[^ ]\\.\n\npositional arguments")
  endforeach()
endif()

if(GSDEM_WITH_PLUGIN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/CMakeLists.txt)
  add_subdirectory(plugin)
endif()

# The command line itself: the version, and the usage when gsdem is given nothing.
add_test(NAME cli.version COMMAND gsdem --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^gsdem [0-9]+\\.[0-9]+")
add_test(NAME cli.usage COMMAND gsdem)
set_tests_properties(cli.usage PROPERTIES PASS_REGULAR_EXPRESSION "calibrate")

# Every repository path the README and docs/ name exists.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs.paths COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_doc_paths.py ${PROJECT_SOURCE_DIR})
endif()

# cmake --install: the program, its libraries, the plugin, the pipelines and examples under a prefix.
set(install_plugin "")
if(GSDEM_WITH_PLUGIN)
  set(install_plugin with-plugin)
endif()
add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR}
  ${CMAKE_BINARY_DIR}/test-install ${install_plugin})

# Bad input: every malformed scene in the fixture folder must fail with a message naming the key.
file(GLOB bad_scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/bad_scenes/*.yaml)
foreach(scene ${bad_scenes})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME bad_scene.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_scene.sh $<TARGET_FILE:gsdem> ${scene})
endforeach()

# The command line itself.
set(expect_error ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh)
add_test(NAME cli.missing_scene_file COMMAND ${expect_error} 2 "no_such_scene.yaml" $<TARGET_FILE:gsdem> check no_such_scene.yaml)
add_test(NAME cli.psd_table2 COMMAND $<TARGET_FILE:gsdem> psd --sand 650 --elements 942 --csv)
set_tests_properties(cli.psd_table2 PROPERTIES PASS_REGULAR_EXPRESSION
  "class,count,diameter_m,core_diameter_m,shell_m,core_stiffness_N_per_m,shell_stiffness_N_per_m,sieve_mm\n0,4,[^\n]*\n1,146,[^\n]*\n2,439,[^\n]*\n3,353,")
add_test(NAME cli.psd_unknown_sand COMMAND ${expect_error} 2 "olivine" $<TARGET_FILE:gsdem> psd --sand olivine)
# calibrate --write that cannot be written is refused before the runs, not after them.
add_test(NAME cli.calibrate_write_directory COMMAND ${expect_error} 2 "--write / is a directory: name a file in it"
         $<TARGET_FILE:gsdem> calibrate ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml --write /)
add_test(NAME cli.check_main_job COMMAND $<TARGET_FILE:gsdem> check ${PROJECT_SOURCE_DIR}/examples/squeeze-650.yaml)
set_tests_properties(cli.check_main_job PROPERTIES PASS_REGULAR_EXPRESSION "contact time")
# What two ranks would hold of the paper's bed: 471 elements each, ghosts within its 11.17 mm reach.
add_test(NAME cli.check_ranks COMMAND $<TARGET_FILE:gsdem> check ${PROJECT_SOURCE_DIR}/examples/squeeze-650.yaml --ranks 2)
set_tests_properties(cli.check_ranks PROPERTIES PASS_REGULAR_EXPRESSION
  "ghosts within 11.17 mm[^\n]*\n  rank 0: 471 elements, [0-9]+ ghosts[^\n]*\n  rank 1: 471 elements")

# The program under mpirun: one rank is the program started by hand, byte for byte; a run on
# several ranks is the one-process run to round-off, stops all its ranks on a guard or a signal, and
# what else runs in one process (psd, study, calibrate) is refused; `check` answers with the columns.
if(GSDEM_WITH_MPI)
  add_test(NAME mpi.run_one_rank COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/one_rank_run.sh ${mpirun} --
           $<TARGET_FILE:gsdem> ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml ${test_work_dir}/mpi_one_rank)
  add_test(NAME mpi.rebalance_one_process_refused COMMAND ${expect_error} 2 "a run in one process has none"
           $<TARGET_FILE:gsdem> run ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml -o ${test_work_dir}/mpi_rebalance_one
           --overwrite -q --rebalance 100)
  add_test(NAME mpi.psd_two_ranks_refused COMMAND ${expect_error} 2 "started on 2 ranks" ${mpirun} -np 2
           $<TARGET_FILE:gsdem> psd)
  add_test(NAME mpi.check_two_ranks COMMAND ${mpirun} -np 2 $<TARGET_FILE:gsdem> check
           ${PROJECT_SOURCE_DIR}/examples/squeeze-650.yaml)
  set_tests_properties(mpi.check_two_ranks PROPERTIES PASS_REGULAR_EXPRESSION
    "on 2 ranks: [^\n]*\n  rank 0: 471 elements, [0-9]+ ghosts[^\n]*\n  rank 1: 471 elements")
  # A speed guard too strict for the fill fires on the rank of the fastest element: every rank stops.
  add_test(NAME mpi.guard_stops_every_rank COMMAND ${expect_error} 2 "the run became unphysical at step" ${mpirun}
           -np 2 $<TARGET_FILE:gsdem> run ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml -o ${test_work_dir}/mpi_guard --overwrite
           -q --threads 1 --set guards.max_shell_per_step=0.001)
  # A core guard too strict for the squeeze: the rank holding the deepest core names it, all stop.
  add_test(NAME mpi.core_guard_stops_every_rank COMMAND ${expect_error} 2 "more than guards.max_core_interpenetration = 0.0001"
           ${mpirun} -np 2 $<TARGET_FILE:gsdem> run ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml
           -o ${test_work_dir}/mpi_core_guard --overwrite -q --threads 1 --set guards.max_core_interpenetration=1e-4)
  add_test(NAME mpi.signals_end_every_rank COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/stop_ranks.sh ${mpirun} --
           $<TARGET_FILE:gsdem> ${PROJECT_SOURCE_DIR}/examples/squeeze-650.yaml ${test_work_dir}/mpi_sigterm)
  add_test(NAME mpi.restart_ranks COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/restart_ranks.sh ${mpirun} --
           $<TARGET_FILE:gsdem> ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml ${test_work_dir}/mpi_restart)
  add_test(NAME mpi.study_ranks COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/study_ranks.sh $<TARGET_FILE:gsdem>
           ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml ${test_work_dir}/mpi_study)
  # The study starts mpirun itself: as root, Open MPI wants to be told (CI builds as root).
  set_tests_properties(mpi.study_ranks PROPERTIES ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  set_tests_properties(mpi.run_one_rank mpi.rebalance_one_process_refused mpi.psd_two_ranks_refused mpi.check_two_ranks mpi.guard_stops_every_rank
                       mpi.core_guard_stops_every_rank mpi.signals_end_every_rank mpi.restart_ranks mpi.study_ranks
                       PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 2)
  if(GSDEM_PVPYTHON)
    set(ranks_plugin -)
    if(TARGET GreenSand)
      set(ranks_plugin $<TARGET_FILE:GreenSand>)
    endif()
    add_test(NAME mpi.run_ranks COMMAND ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/parallel/ranks_run.py
             $<TARGET_FILE:gsdem> ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml ${test_work_dir}/mpi_ranks_run
             ${ranks_plugin} ${mpirun})
    add_test(NAME mpi.run_pattern_ranks COMMAND ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/parallel/ranks_pattern.py
             $<TARGET_FILE:gsdem> ${PROJECT_SOURCE_DIR}/examples/pattern-step.yaml ${test_work_dir}/mpi_ranks_pattern
             ${mpirun})
    add_test(NAME mpi.restart_other_ranks COMMAND ${GSDEM_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/parallel/restart_other_ranks.py
             $<TARGET_FILE:gsdem> ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml ${test_work_dir}/mpi_restart_other_ranks
             ${mpirun})
    set_tests_properties(mpi.run_ranks mpi.run_pattern_ranks mpi.restart_other_ranks PROPERTIES LABELS mpi TIMEOUT 600
                         PROCESSORS 4)
  endif()
  # The GreenSand reader and filters under `mpirun pvbatch`: each rank its pieces, the numbers of one.
  find_program(GSDEM_PVBATCH pvbatch)
  if(GSDEM_PVBATCH AND TARGET GreenSand)
    add_test(NAME mpi.pvbatch_ranks COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/pvbatch_ranks.sh ${mpirun} --
             $<TARGET_FILE:gsdem> ${GSDEM_PVBATCH} $<TARGET_FILE:GreenSand> ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml
             ${test_work_dir}/mpi_pvbatch_ranks)
    set_tests_properties(mpi.pvbatch_ranks PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS 4)
  endif()
endif()

if(TARGET gsdem_catalyst AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/catalyst/CMakeLists.txt)
  add_subdirectory(catalyst)
endif()

# Mutated scenes (a seeded generator, tests/fuzz/fuzz_scenes.py): `check` refuses each with a
# message naming the key or line, or a short run of it ends finished or failed, never a crash, a
# hang or a NaN. A few minutes; alone: `ctest --test-dir build -L fuzz`.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME fuzz.scenes COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_scenes.py
           $<TARGET_FILE:gsdem> --count 500 --seed 1 --keep ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  set_tests_properties(fuzz.scenes PROPERTIES LABELS fuzz TIMEOUT 1800)
  # Mutated study files against `study plan` (and --slurm): refused naming a key, or planned.
  add_test(NAME fuzz.studies COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_studies.py
           $<TARGET_FILE:gsdem> --count 100 --seed 1 --keep ${CMAKE_CURRENT_BINARY_DIR}/fuzz_studies)
  set_tests_properties(fuzz.studies PROPERTIES LABELS fuzz TIMEOUT 900)
endif()

# The Python module (python/): pytest in python3 (tests/python/test_gsdem.py), and pvpython.
if(TARGET gsdem_python AND Python3_Interpreter_FOUND)
  set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GSDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};GSDEM_BIN=$<TARGET_FILE:gsdem>")
  add_test(NAME python.module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.module PROPERTIES LABELS python ENVIRONMENT "${python_env}" TIMEOUT 600)
  find_program(GSDEM_PVPYTHON_FOR_MODULE pvpython)
  if(GSDEM_PVPYTHON_FOR_MODULE)
    add_test(NAME python.pvpython COMMAND ${GSDEM_PVPYTHON_FOR_MODULE} ${CMAKE_CURRENT_SOURCE_DIR}/python/pvpython_gsdem.py
             ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml)
    set_tests_properties(python.pvpython PROPERTIES LABELS python ENVIRONMENT "${python_env}" PASS_REGULAR_EXPRESSION "PASS")
  endif()
endif()

# Runs on two threads killed and continued (kill -9 at random moments, tests/output/kill_restart.sh).
add_test(NAME output.kill_restart COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output/kill_restart.sh $<TARGET_FILE:gsdem>
         ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml 6)
set_tests_properties(output.kill_restart PROPERTIES PROCESSORS 2)
add_test(NAME output.foreign_checkpoint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output/foreign_checkpoint.sh $<TARGET_FILE:gsdem>
         ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml ${test_work_dir}/foreign_checkpoint)
set_tests_properties(output.foreign_checkpoint PROPERTIES PROCESSORS 2)  # the other run on two threads
# A disk that fills up during a run (a 600 KB tmpfs; skipped where it cannot be mounted).
add_test(NAME output.full_disk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output/full_disk.sh $<TARGET_FILE:gsdem>
         ${PROJECT_SOURCE_DIR}/examples/tiny-squeeze.yaml)
set_tests_properties(output.full_disk PROPERTIES SKIP_RETURN_CODE 77)
# The output contract (docs/output.md's table) against a run's files and the names the plugin, the
# Catalyst adaptor and the pipelines use.
if(Python3_Interpreter_FOUND)
  add_test(NAME output.contract COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/output/test_output_contract.py
           ${PROJECT_SOURCE_DIR} $<TARGET_FILE:gsdem> ${test_work_dir})
endif()
