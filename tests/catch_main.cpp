// The test programs' main. With the input stage built (GSDEM_TESTS_READ_SURFACE_FILES), scenes read
// their patterns' surface files as the gsdem program does.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#ifdef GSDEM_TESTS_READ_SURFACE_FILES
#include "input/surface_file.hpp"
#endif

int main(int argc, char* argv[]) {
#ifdef GSDEM_TESTS_READ_SURFACE_FILES
  gsdem::use_surface_file_reader();
#endif
  return Catch::Session().run(argc, argv);
}
