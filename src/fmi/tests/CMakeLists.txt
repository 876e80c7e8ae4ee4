# The test FMUs (plain C, built and packed here), koppla_fmi's unit and import tests, and the
# `koppla fmu` CLI tests.
set(KOPPLA_FMU_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fmus)
set(KOPPLA_TEST_FMU_DIR ${CMAKE_CURRENT_BINARY_DIR}/fmus)

add_executable(koppla_pack_fmu fmus/PackFmu.cpp)
target_link_libraries(koppla_pack_fmu PRIVATE koppla::fmi koppla_warnings)

# koppla_test_fmu_binary(<target> <model> [DEFINITIONS ...]): the shared library of a test model,
# exporting nothing but the fmi2* functions that fmi2Adapter.c defines.
function(koppla_test_fmu_binary target model)
  cmake_parse_arguments(ARG "" "" "DEFINITIONS" ${ARGN})
  add_library(${target} MODULE fmus/fmi2Adapter.c fmus/${model}.c)
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME ${model}
    C_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/binaries/${target})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src ${KOPPLA_FMU_SOURCES})
  target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_link_libraries(${target} PRIVATE m)
endfunction()

# koppla_test_fmu(<name> ENTRIES <entry>=<file>... DEPENDS ...): packs <name>.fmu.
set(KOPPLA_TEST_FMU_FILES)
function(koppla_test_fmu name)
  cmake_parse_arguments(ARG "" "" "ENTRIES;DEPENDS" ${ARGN})
  set(out ${KOPPLA_TEST_FMU_DIR}/${name}.fmu)
  set(files)
  foreach(entry IN LISTS ARG_ENTRIES)
    string(REGEX REPLACE "^[^=]*=" "" file "${entry}")
    if(NOT file MATCHES "^\\$<")
      list(APPEND files ${file})
    endif()
  endforeach()
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${KOPPLA_TEST_FMU_DIR}
    COMMAND koppla_pack_fmu ${out} ${ARG_ENTRIES}
    DEPENDS koppla_pack_fmu ${files} ${ARG_DEPENDS}
    COMMENT "Packing test FMU ${name}.fmu" VERBATIM)
  set(KOPPLA_TEST_FMU_FILES ${KOPPLA_TEST_FMU_FILES} ${out} PARENT_SCOPE)
endfunction()

koppla_test_fmu_binary(koppla_test_fmu_ball BouncingBall)
koppla_test_fmu_binary(koppla_test_fmu_vdp VanDerPol)
koppla_test_fmu_binary(koppla_test_fmu_ball_missing_symbol BouncingBall
  DEFINITIONS OMIT_fmi2GetStringStatus)
koppla_test_fmu_binary(koppla_test_fmu_ball_crash BouncingBall DEFINITIONS CRASH_IN_DO_STEP)
# Its null store must reach the CPU as a SIGSEGV: under the sanitize preset UBSan would stop it first.
target_compile_options(koppla_test_fmu_ball_crash PRIVATE -fno-sanitize=undefined)
koppla_test_fmu_binary(koppla_test_fmu_ball_hang BouncingBall DEFINITIONS HANG_IN_DO_STEP)

set(ball_so "$<TARGET_FILE:koppla_test_fmu_ball>")
set(solver "resources/solver.txt=${KOPPLA_FMU_SOURCES}/solver.txt")
koppla_test_fmu(BouncingBall
  ENTRIES modelDescription.xml=${KOPPLA_FMU_SOURCES}/BouncingBall.xml
    binaries/linux64/BouncingBall.so=${ball_so} ${solver}
  DEPENDS koppla_test_fmu_ball)
koppla_test_fmu(VanDerPol
  ENTRIES modelDescription.xml=${KOPPLA_FMU_SOURCES}/VanDerPol.xml
    binaries/linux64/VanDerPol.so=$<TARGET_FILE:koppla_test_fmu_vdp> ${solver}
  DEPENDS koppla_test_fmu_vdp)

# The ball that ends the simulation itself at 0.25 s (fmi2Discard + fmi2Terminated).
koppla_test_fmu(BouncingBallStops
  ENTRIES modelDescription.xml=${KOPPLA_FMU_SOURCES}/BouncingBall.xml
    binaries/linux64/BouncingBall.so=${ball_so}
    resources/solver.txt=${KOPPLA_FMU_SOURCES}/solver_stops.txt
  DEPENDS koppla_test_fmu_ball)

# Broken FMUs, each with one defect, made from the ball's files.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${KOPPLA_FMU_SOURCES}/BouncingBall.xml)
file(READ ${KOPPLA_FMU_SOURCES}/BouncingBall.xml ball_xml)
set(xml_dir ${CMAKE_CURRENT_BINARY_DIR}/xml)
string(REPLACE "{5f1c2e0a-7d3b-4c59-9a8e-0b6f4d2c1a01}" "{00000000-0000-0000-0000-000000000000}"
  wrong_guid_xml "${ball_xml}")
file(GENERATE OUTPUT ${xml_dir}/WrongGuid.xml CONTENT "${wrong_guid_xml}")
# Cut inside <ModelVariables>: the document ends with open elements.
string(FIND "${ball_xml}" "<!-- 4 -->" cut)
string(SUBSTRING "${ball_xml}" 0 ${cut} malformed_xml)
file(GENERATE OUTPUT ${xml_dir}/Malformed.xml CONTENT "${malformed_xml}")
# A fixed parameter made continuous: causality parameter does not go with variability continuous.
string(REPLACE "causality=\"parameter\" variability=\"fixed\"" "causality=\"parameter\" variability=\"continuous\""
  rule_xml "${ball_xml}")
file(GENERATE OUTPUT ${xml_dir}/RuleViolation.xml CONTENT "${rule_xml}")
# The parameter e without its start value (start-required).
string(REPLACE "<Real start=\"0.7\" min=\"0\" max=\"1\"/>" "<Real min=\"0\" max=\"1\"/>"
  no_start_xml "${ball_xml}")
file(GENERATE OUTPUT ${xml_dir}/ParameterNoStart.xml CONTENT "${no_start_xml}")
# e given g's value reference: two variables with start values share valueReference 5.
string(REPLACE "name=\"e\" valueReference=\"6\"" "name=\"e\" valueReference=\"5\""
  duplicate_vr_xml "${ball_xml}")
file(GENERATE OUTPUT ${xml_dir}/DuplicateValueReference.xml CONTENT "${duplicate_vr_xml}")

koppla_test_fmu(BadNoModelDescription
  ENTRIES binaries/linux64/BouncingBall.so=${ball_so} ${solver} DEPENDS koppla_test_fmu_ball)
koppla_test_fmu(BadMalformedXml
  ENTRIES modelDescription.xml=${xml_dir}/Malformed.xml binaries/linux64/BouncingBall.so=${ball_so}
    ${solver}
  DEPENDS koppla_test_fmu_ball)
koppla_test_fmu(BadWrongGuid
  ENTRIES modelDescription.xml=${xml_dir}/WrongGuid.xml binaries/linux64/BouncingBall.so=${ball_so}
    ${solver}
  DEPENDS koppla_test_fmu_ball)
koppla_test_fmu(BadNoBinary
  ENTRIES modelDescription.xml=${KOPPLA_FMU_SOURCES}/BouncingBall.xml ${solver})
# A text file where the shared library should be: dlopen fails.
koppla_test_fmu(BadLibrary
  ENTRIES modelDescription.xml=${KOPPLA_FMU_SOURCES}/BouncingBall.xml
    binaries/linux64/BouncingBall.so=${KOPPLA_FMU_SOURCES}/solver.txt ${solver})
koppla_test_fmu(BadMissingSymbol
  ENTRIES modelDescription.xml=${KOPPLA_FMU_SOURCES}/BouncingBall.xml
    binaries/linux64/BouncingBall.so=$<TARGET_FILE:koppla_test_fmu_ball_missing_symbol> ${solver}
  DEPENDS koppla_test_fmu_ball_missing_symbol)
koppla_test_fmu(BadRuleViolation
  ENTRIES modelDescription.xml=${xml_dir}/RuleViolation.xml
    binaries/linux64/BouncingBall.so=${ball_so} ${solver}
  DEPENDS koppla_test_fmu_ball)
koppla_test_fmu(BadParameterNoStart
  ENTRIES modelDescription.xml=${xml_dir}/ParameterNoStart.xml
    binaries/linux64/BouncingBall.so=${ball_so} ${solver}
  DEPENDS koppla_test_fmu_ball)
koppla_test_fmu(BadDuplicateValueReference
  ENTRIES modelDescription.xml=${xml_dir}/DuplicateValueReference.xml
    binaries/linux64/BouncingBall.so=${ball_so} ${solver}
  DEPENDS koppla_test_fmu_ball)
koppla_test_fmu(BadNoResources
  ENTRIES modelDescription.xml=${KOPPLA_FMU_SOURCES}/BouncingBall.xml
    binaries/linux64/BouncingBall.so=${ball_so}
  DEPENDS koppla_test_fmu_ball)

# FMUs whose own code fails: fmi2DoStep crashes (SIGSEGV) or never returns. `fmu check` runs the
# binary in a child process and reports the signal, or the time out, and the call.
koppla_test_fmu(BadCrashInDoStep
  ENTRIES modelDescription.xml=${KOPPLA_FMU_SOURCES}/BouncingBall.xml
    binaries/linux64/BouncingBall.so=$<TARGET_FILE:koppla_test_fmu_ball_crash> ${solver}
  DEPENDS koppla_test_fmu_ball_crash)
koppla_test_fmu(BadHangInDoStep
  ENTRIES modelDescription.xml=${KOPPLA_FMU_SOURCES}/BouncingBall.xml
    binaries/linux64/BouncingBall.so=$<TARGET_FILE:koppla_test_fmu_ball_hang> ${solver}
  DEPENDS koppla_test_fmu_ball_hang)

# A good FMU that allows one instance per loaded library.
string(REPLACE "canNotUseMemoryManagementFunctions=\"true\"/>"
  "canNotUseMemoryManagementFunctions=\"true\" canBeInstantiatedOnlyOncePerProcess=\"true\"/>"
  once_xml "${ball_xml}")
file(GENERATE OUTPUT ${xml_dir}/OncePerProcess.xml CONTENT "${once_xml}")
koppla_test_fmu(OncePerProcess
  ENTRIES modelDescription.xml=${xml_dir}/OncePerProcess.xml
    binaries/linux64/BouncingBall.so=${ball_so} ${solver}
  DEPENDS koppla_test_fmu_ball)

# The ball packed as the Reference FMUs are, with `cmake -E tar --format=zip` (libarchive writes
# data descriptors; a too strict reader refuses them).
set(tar_stage ${CMAKE_CURRENT_BINARY_DIR}/tar_stage)
set(tar_fmu ${KOPPLA_TEST_FMU_DIR}/BouncingBallTar.fmu)
add_custom_command(OUTPUT ${tar_fmu}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${tar_stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${tar_stage}/binaries/linux64 ${tar_stage}/resources
    ${KOPPLA_TEST_FMU_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${KOPPLA_FMU_SOURCES}/BouncingBall.xml
    ${tar_stage}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E copy ${ball_so} ${tar_stage}/binaries/linux64/BouncingBall.so
  COMMAND ${CMAKE_COMMAND} -E copy ${KOPPLA_FMU_SOURCES}/solver.txt ${tar_stage}/resources/
  COMMAND ${CMAKE_COMMAND} -E chdir ${tar_stage}
    ${CMAKE_COMMAND} -E tar cf ${tar_fmu} --format=zip modelDescription.xml binaries resources
  DEPENDS koppla_test_fmu_ball ${KOPPLA_FMU_SOURCES}/BouncingBall.xml ${KOPPLA_FMU_SOURCES}/solver.txt
  COMMENT "Packing test FMU BouncingBallTar.fmu with cmake -E tar" VERBATIM)
list(APPEND KOPPLA_TEST_FMU_FILES ${tar_fmu})

foreach(variant IN ITEMS once_xml wrong_guid_xml malformed_xml rule_xml no_start_xml duplicate_vr_xml)
  if("${${variant}}" STREQUAL "${ball_xml}")
    message(FATAL_ERROR "${variant}: the edit of BouncingBall.xml did not apply")
  endif()
endforeach()

add_custom_target(koppla_test_fmus ALL DEPENDS ${KOPPLA_TEST_FMU_FILES})

# Each good test binary exports exactly the 34 co-simulation functions.
foreach(target IN ITEMS koppla_test_fmu_ball koppla_test_fmu_vdp)
  add_test(NAME fmi.exports.${target}
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=$<TARGET_FILE:${target}>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckExports.cmake)
endforeach()

set(fmi_test_definitions
  KOPPLA_TEST_FMU_DIR="${KOPPLA_TEST_FMU_DIR}"
  KOPPLA_TEST_FMU_SOURCES="${KOPPLA_FMU_SOURCES}")

koppla_add_test(koppla_fmi_tests
  SOURCES ModelDescriptionTest.cpp ModelDescriptionRulesTest.cpp FileUriTest.cpp ZipTest.cpp
    FmuImportTest.cpp FmuFatalTest.cpp FmuSimulationTest.cpp
  DEPENDS koppla::fmi koppla_test_support koppla_libzip)
target_compile_definitions(koppla_fmi_tests PRIVATE ${fmi_test_definitions})
add_dependencies(koppla_fmi_tests koppla_test_fmus)

# `koppla fmu run|info|check` through the koppla binary.
koppla_add_test(koppla_fmi_cli_tests
  SOURCES FmuCliTest.cpp
  DEPENDS koppla::fmi koppla_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(koppla_fmi_cli_tests PRIVATE ${fmi_test_definitions}
  KOPPLA_CLI="$<TARGET_FILE:koppla>")
add_dependencies(koppla_fmi_cli_tests koppla_test_fmus koppla)
