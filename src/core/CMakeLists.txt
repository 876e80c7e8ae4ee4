koppla_add_library(core
  SOURCES Error.cpp Log.cpp Table.cpp TextFile.cpp
  DEPENDS fmt::fmt)

if(KOPPLA_BUILD_TESTS)
  koppla_add_test(koppla_core_tests
    SOURCES tests/TableTest.cpp
    DEPENDS koppla::core)
endif()
