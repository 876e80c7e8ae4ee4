# The component library is globbed: adding a component is its file pair plus one registry line.
file(GLOB KOPPLA_TLM_COMPONENT_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/components/*/*.cpp)

koppla_add_library(tlm
  SOURCES
    HotMemory.cpp Node.cpp Component.cpp System.cpp Simulation.cpp Registry.cpp
    components/registry.cpp
    ${KOPPLA_TLM_COMPONENT_SOURCES}
  DEPENDS koppla::core)

if(KOPPLA_BUILD_TESTS)
  file(GLOB KOPPLA_TLM_TEST_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/components/*/tests/*.cpp)
  koppla_add_test(koppla_tlm_tests
    SOURCES ${KOPPLA_TLM_TEST_SOURCES}
    DEPENDS koppla::tlm koppla_test_support)
endif()
