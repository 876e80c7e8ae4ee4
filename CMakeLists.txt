cmake_minimum_required(VERSION 3.25)
project(koppla VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(KOPPLA_BUILD_TESTS "Build the unit and integration tests" ON)
option(KOPPLA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
set(KOPPLA_TEST_TIMEOUT 300 CACHE STRING "Seconds each GoogleTest case may take (the debug preset: 1500)")
# The libFuzzer programs of tests/fuzz (the fuzz preset: clang, ASan + UBSan, coverage for
# libFuzzer in every library). Off: the normal build replays their corpora in CTest instead.
option(KOPPLA_FUZZ "Build the libFuzzer targets (clang only; docs/fuzzing.md)" OFF)
if(KOPPLA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KOPPLA_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -Wno-pass-failed) # (the sanitizers' instrumentation defeats omp simd)
  add_link_options(-fsanitize=address,undefined)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every third-party dependency is a Debian package; tools/dependencies.txt lists them.
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
# Gmsh's C++ API (libgmsh-dev ships gmsh.h and libgmsh.so, no CMake package): koppla fe mesh.
find_path(KOPPLA_GMSH_INCLUDE_DIR gmsh.h)
find_library(KOPPLA_GMSH_LIBRARY gmsh)
if(NOT KOPPLA_GMSH_INCLUDE_DIR OR NOT KOPPLA_GMSH_LIBRARY)
  message(FATAL_ERROR "Gmsh's C++ API not found (gmsh.h, libgmsh): install libgmsh-dev "
    "(tools/install-deps)")
endif()
add_library(koppla_gmsh_api INTERFACE)
target_include_directories(koppla_gmsh_api SYSTEM INTERFACE ${KOPPLA_GMSH_INCLUDE_DIR})
target_link_libraries(koppla_gmsh_api INTERFACE ${KOPPLA_GMSH_LIBRARY})
if(KOPPLA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
if(KOPPLA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Shared warning set for all koppla targets.
add_library(koppla_warnings INTERFACE)
target_compile_options(koppla_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# Where tests find the third-party validation data (read-only, outside the tree).
set(KOPPLA_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared folder (design, seed, external data)")

include(cmake/KopplaTargets.cmake)

if(CMAKE_BUILD_TYPE STREQUAL "Release")
  # The TLM kernels are scalar code. GCC's SLP vectoriser packs some of their locals into vector
  # stores that scalar loads then read back through the stack; depending on the stack's
  # alignment (randomised per process) store forwarding fails and the same run took 1.5x longer
  # in about half of all processes. Loop vectorisation stays on.
  add_compile_options(-fno-tree-slp-vectorize)
  add_link_options(-fno-tree-slp-vectorize)
  # sqrt without the errno branch, and floating-point code that may be speculated; neither
  # changes a single result bit (no -ffast-math: results stay bit-identical to Hopsan's).
  add_compile_options(-fno-math-errno -fno-trapping-math)
  add_link_options(-fno-math-errno -fno-trapping-math)
  # Component step() bodies live in their own .cpp; LTO lets the per-type step loops inline them
  # (a few per cent). Off by default: GCC generates a library's code again for every program that
  # links it, and with ~280 components and ~20 test programs that took the test workflow past
  # 20 minutes on 2 cores. -DKOPPLA_LTO=ON for a production build.
  option(KOPPLA_LTO "Link-time optimisation of the Release build" OFF)
  if(KOPPLA_LTO)
    include(CheckIPOSupported)
    check_ipo_supported(RESULT KOPPLA_IPO_SUPPORTED OUTPUT KOPPLA_IPO_MESSAGE)
    if(KOPPLA_IPO_SUPPORTED)
      set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
    endif()
  endif()
endif()

if(KOPPLA_BUILD_TESTS)
  add_library(koppla_test_support INTERFACE)
  target_include_directories(koppla_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests/support)
endif()

add_subdirectory(src/core)
add_subdirectory(src/tlm)
add_subdirectory(src/hmf)
add_subdirectory(src/report)
# Libraries still being built up land one folder at a time (each folder's CMakeLists.txt defines
# its target); the CLI links what exists.
foreach(lib fe dyna gmsh fmi link cosim)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${lib}/CMakeLists.txt)
    add_subdirectory(src/${lib})
  endif()
endforeach()
add_subdirectory(apps/koppla)
if(KOPPLA_BUILD_TESTS)
  add_subdirectory(tests)
elseif(KOPPLA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(KOPPLA_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
