find_package(Catch2 REQUIRED)
include(Catch)
add_executable(gsdem_tests catch_main.cpp)
target_link_libraries(gsdem_tests PRIVATE gsdem::solver Catch2::Catch2)
catch_discover_tests(gsdem_tests)

if(GSDEM_WITH_PLUGIN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/CMakeLists.txt)
  add_subdirectory(plugin)
endif()
