# LS-DYNA keyword decks -> fe::Model. Only the plain description src/fe/Model.hpp (header only)
# is needed from the solver's folder; koppla_dyna does not link the solver.
koppla_add_library(dyna
  SOURCES Card.cpp DeckReader.cpp DeckBuilder.cpp DeckBuilderConditions.cpp DeckBuilderContact.cpp DeckBuilderSets.cpp DeckGeometry.cpp
  DeckWriter.cpp
  DEPENDS koppla::core)

if(KOPPLA_BUILD_TESTS)
  file(GLOB KOPPLA_DYNA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  koppla_add_test(koppla_dyna_tests
    SOURCES ${KOPPLA_DYNA_TEST_SOURCES}
    DEPENDS koppla::dyna koppla_test_support)
endif()
