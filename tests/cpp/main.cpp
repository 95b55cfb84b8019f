// Catch2 v2: the test runner's main(). (With Catch2 v3 this file is not compiled; Catch2WithMain is used.)
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
