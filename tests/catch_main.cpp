// The test programs' main. With the input stage built (GSDEM_TESTS_READ_SURFACE_FILES), scenes read
// their patterns' surface files as the gsdem program does. Started by mpirun, the program runs on
// its ranks (the cases tagged [mpi] are collective: ctest -L mpi).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#ifdef GSDEM_TESTS_READ_SURFACE_FILES
#include "input/surface_file.hpp"
#endif
#include "parallel/communicator.hpp"

int main(int argc, char* argv[]) {
  const gsdem::MpiSession mpi(argc, argv);  // only when started by mpirun
#ifdef GSDEM_TESTS_READ_SURFACE_FILES
  gsdem::use_surface_file_reader();
#endif
  return Catch::Session().run(argc, argv);
}
