# koppla_add_library(<name> SOURCES ... DEPENDS ...)
#   Creates koppla_<name> with alias koppla::<name>; include root is src/.
function(koppla_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(koppla_${name} STATIC ${ARG_SOURCES})
  add_library(koppla::${name} ALIAS koppla_${name})
  target_include_directories(koppla_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(koppla_${name} PUBLIC ${ARG_DEPENDS} PRIVATE koppla_warnings ${ARG_PRIVATE_DEPENDS})
endfunction()

# koppla_add_test(<name> SOURCES ... DEPENDS ... [TEST_PREFIX <prefix>])
#   A GoogleTest executable registered in CTest (one CTest entry per test case). TEST_PREFIX goes
#   before each CTest name ("link." gives link.Frame.HelloRoundTrips, so `ctest -R link` finds them).
function(koppla_add_test name)
  cmake_parse_arguments(ARG "" "TEST_PREFIX" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest_main koppla_warnings)
  target_compile_definitions(${name} PRIVATE
    KOPPLA_SHARED_DIR="${KOPPLA_SHARED_DIR}"
    KOPPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(prefix)
  if(ARG_TEST_PREFIX)
    set(prefix TEST_PREFIX ${ARG_TEST_PREFIX})
  endif()
  # Debug with the sanitizers runs the FE tests 10-30 times slower: the debug preset raises this.
  gtest_discover_tests(${name} ${prefix} DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT ${KOPPLA_TEST_TIMEOUT})
endfunction()
