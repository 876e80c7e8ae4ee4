koppla_add_library(core
  SOURCES Error.cpp Log.cpp Table.cpp TextFile.cpp
    analysis/Series.cpp analysis/Cycles.cpp analysis/Peaks.cpp analysis/Compare.cpp
    analysis/Convergence.cpp
  DEPENDS fmt::fmt)

if(KOPPLA_BUILD_TESTS)
  koppla_add_test(koppla_core_tests
    SOURCES tests/TableTest.cpp
      tests/SeriesTest.cpp tests/CyclesTest.cpp tests/PeaksTest.cpp tests/CompareTest.cpp
      tests/ConvergenceTest.cpp
    DEPENDS koppla::core koppla_test_support)
endif()
