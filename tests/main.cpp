// The Catch2 main; every test lives in a *_test.cpp file beside this one.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
