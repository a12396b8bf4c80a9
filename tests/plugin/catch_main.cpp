// Catch2 v2 main for the plugin's C++ tests (the filters through VTK alone, no proxies).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
