# koppla_fe_output: what the explicit FE solver writes (CSV histories, VTU/PVD, summary.json) and
# the model check behind `koppla fe check` (element quality, critical step, mass). Needs only the
# header types of fe/Model.hpp and fe/Solver.hpp, not the solver itself.
koppla_add_library(fe_output
  SOURCES ElementQuality.cpp ModelCheck.cpp SegmentArea.cpp HistoryWriters.cpp VtuWriter.cpp RunSummary.cpp
  DEPENDS koppla::core
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

if(KOPPLA_BUILD_TESTS)
  koppla_add_test(koppla_fe_output_tests
    SOURCES tests/ElementQualityTest.cpp tests/ModelCheckTest.cpp tests/SegmentAreaTest.cpp tests/HistoryWritersTest.cpp
      tests/VtuWriterTest.cpp tests/RunSummaryTest.cpp
    DEPENDS koppla::fe_output koppla_test_support pugixml::pugixml nlohmann_json::nlohmann_json)
endif()

# koppla_fe_run: a whole run with its output (RunDriver), for the CLI and the tests; it needs the
# solver (src/fe/solver, target koppla_fe, defined after this folder).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../solver/CMakeLists.txt)
  koppla_add_library(fe_run
    SOURCES RunDriver.cpp RunOutputs.cpp
    DEPENDS koppla::fe_output koppla::fe)
  if(KOPPLA_BUILD_TESTS)
    koppla_add_test(koppla_fe_run_tests
      SOURCES tests/RunDriverTest.cpp
      DEPENDS koppla::fe_run koppla_test_support nlohmann_json::nlohmann_json)
  endif()
endif()
