# Fuzzing every reader (docs/fuzzing.md): one libFuzzer target per input format, each a
# LLVMFuzzerTestOneInput in targets/<name>.cpp, with its seed corpus in corpus/<name>/.
#
# The normal build (g++) links each target with ReplayMain.cpp, and CTest replays its corpus
# (fuzz.replay.<name>): an input that once crashed a reader stays in the corpus and is tried on
# every run. The fuzz preset (clang 14, KOPPLA_FUZZ=ON, ASan + UBSan, coverage) builds the same
# targets as libFuzzer programs fuzz_<name>; `tools/fuzz NAME SECONDS` runs one.

set(KOPPLA_FUZZ_TARGETS hmf expression hvc deck model_description csv frame)
set(fuzz_deps_hmf koppla::hmf)
set(fuzz_deps_expression koppla::hmf)
set(fuzz_deps_hvc koppla::hmf)
set(fuzz_deps_deck koppla::dyna koppla::fe koppla::cosim)
set(fuzz_deps_model_description koppla::fmi)
set(fuzz_deps_csv koppla::core)
set(fuzz_deps_frame koppla::link)

add_library(koppla_fuzz_input STATIC FuzzInput.cpp)
target_include_directories(koppla_fuzz_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(koppla_fuzz_input PRIVATE koppla_warnings)

foreach(name IN LISTS KOPPLA_FUZZ_TARGETS)
  if(KOPPLA_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} targets/${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target koppla_fuzz_replay_${name})
    add_executable(${target} targets/${name}.cpp ReplayMain.cpp)
    add_test(NAME fuzz.replay.${name}
      COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  target_link_libraries(${target} PRIVATE koppla_fuzz_input ${fuzz_deps_${name}} koppla_warnings)
endforeach()
