# Export: the model description, the runtime through koppla's importer and through an independent
# C importer, the exported symbols, and the round trip through FMIWrapperQ.
koppla_add_test(koppla_fmi_export_tests
  SOURCES FmuExportTest.cpp FmuRuntimeTest.cpp RoundTripTest.cpp
  DEPENDS koppla::fmi_export koppla::fmi_components koppla_test_support)
add_dependencies(koppla_fmi_export_tests koppla_fmu_runtime)

# koppla_fmu_runtime.so exports exactly the 34 co-simulation functions (nm -D --defined-only).
add_test(NAME fmi.exports.koppla_fmu_runtime
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=$<TARGET_FILE:koppla_fmu_runtime>
    -P ${PROJECT_SOURCE_DIR}/src/fmi/tests/CheckExports.cmake)

# An importer written from the standard in plain C (no koppla code) on an FMU exported by the CLI.
add_executable(koppla_independent_importer IndependentImporter.c)
target_compile_options(koppla_independent_importer PRIVATE -Wall -Wextra)
target_link_libraries(koppla_independent_importer PRIVATE ${CMAKE_DL_LIBS} m)
add_test(NAME fmi.export.independent_importer
  COMMAND ${CMAKE_COMMAND} -DKOPPLA=$<TARGET_FILE:koppla>
    -DIMPORTER=$<TARGET_FILE:koppla_independent_importer>
    -DMODEL=${CMAKE_CURRENT_SOURCE_DIR}/data/laminar.hmf
    "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/independent importer"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunIndependentImporter.cmake)

# `koppla fmu export` on the command line: the example, koppla's own check and run of the result,
# and bad input (one line on stderr naming the file, exit 2).
set(cli_dir "${CMAKE_CURRENT_BINARY_DIR}/cli export")
set(example_fmu "${cli_dir}/orifice volume.fmu")
function(koppla_export_cli_test name exit)
  cmake_parse_arguments(ARG "" "ERR_REGEX;OUT_REGEX;FIXTURE;REQUIRES" "CMD" ${ARGN})
  set(defs -DEXIT=${exit})
  if(ARG_ERR_REGEX)
    list(APPEND defs "-DERR_REGEX=${ARG_ERR_REGEX}")
  endif()
  if(ARG_OUT_REGEX)
    list(APPEND defs "-DOUT_REGEX=${ARG_OUT_REGEX}")
  endif()
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:koppla>;${ARG_CMD}")
  add_test(NAME cli.fmu_export.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs}
      -P ${PROJECT_SOURCE_DIR}/tests/integration/ExpectExit.cmake)
  if(ARG_FIXTURE)
    set_tests_properties(cli.fmu_export.${name} PROPERTIES FIXTURES_SETUP ${ARG_FIXTURE})
  endif()
  if(ARG_REQUIRES)
    set_tests_properties(cli.fmu_export.${name} PROPERTIES FIXTURES_REQUIRED ${ARG_REQUIRES})
  endif()
endfunction()
file(MAKE_DIRECTORY "${cli_dir}")
koppla_export_cli_test(example 0 FIXTURE exported_example
  CMD fmu export ${PROJECT_SOURCE_DIR}/examples/fmu/orifice_volume.hmf -o ${example_fmu}
  OUT_REGEX "wrote .*orifice volume.fmu .modelIdentifier orifice_volume.*2 inputs, 5 outputs, 5 parameters")
koppla_export_cli_test(check 0 REQUIRES exported_example
  CMD fmu check ${example_fmu} OUT_REGEX "passed: 0 error")
koppla_export_cli_test(run 0 REQUIRES exported_example
  CMD fmu run ${example_fmu} --set Pin.P1.c=50e5 --set Pin.P1.Zc=1e9 --stop 0.01 -o "${cli_dir}/run.csv")
koppla_export_cli_test(bad.no_interface 2
  CMD fmu export ${CMAKE_CURRENT_SOURCE_DIR}/data/no_interface.hmf -o "${cli_dir}/x.fmu"
  ERR_REGEX "no_interface.hmf: the model has no interface component")
koppla_export_cli_test(bad.runtime 2
  CMD fmu export ${CMAKE_CURRENT_SOURCE_DIR}/data/laminar.hmf -o "${cli_dir}/x.fmu" --runtime /no/such.so
  ERR_REGEX "the FMU runtime library '/no/such.so' does not exist")
koppla_export_cli_test(bad.identifier 2
  CMD fmu export ${CMAKE_CURRENT_SOURCE_DIR}/data/laminar.hmf -o "${cli_dir}/x.fmu" --model-identifier "a b"
  ERR_REGEX "--model-identifier 'a b' is not a C identifier")
