// Catch2 v2 needs one translation unit to define its main(); with v3 the
// tests link Catch2::Catch2WithMain and this file is not built.
#define CATCH_CONFIG_MAIN
#include "test_framework.hpp"
