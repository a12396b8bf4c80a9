find_package(Catch2 REQUIRED)
include(Catch)

# One test file per solver source file (tests/test_<concept>.cpp), plus whole-run physics tests.
file(GLOB solver_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gsdem_tests catch_main.cpp ${solver_tests})
target_link_libraries(gsdem_tests PRIVATE gsdem::solver Catch2::Catch2)
# Tests run in their own folder under the build tree (they write small files).
set(test_work_dir ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${test_work_dir})
catch_discover_tests(gsdem_tests WORKING_DIRECTORY ${test_work_dir}
  PROPERTIES ENVIRONMENT "GSDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};GSDEM_BIN=$<TARGET_FILE:gsdem>")

if(GSDEM_WITH_PLUGIN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/CMakeLists.txt)
  add_subdirectory(plugin)
endif()
