# CLI-level tests: the koppla binary on good and bad input.
set(KOPPLA_HMF_DATA ${PROJECT_SOURCE_DIR}/tests/data/hmf)
set(KOPPLA_VALIDATION ${KOPPLA_SHARED_DIR}/external/hopsan-validation)

function(koppla_cli_test name exit)
  cmake_parse_arguments(ARG "" "ERR_REGEX;OUT_REGEX" "CMD" ${ARGN})
  set(defs -DEXIT=${exit})
  if(ARG_ERR_REGEX)
    list(APPEND defs "-DERR_REGEX=${ARG_ERR_REGEX}")
  endif()
  if(ARG_OUT_REGEX)
    list(APPEND defs "-DOUT_REGEX=${ARG_OUT_REGEX}")
  endif()
  # The command travels as one |-separated string (paths may hold spaces, not bars).
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:koppla>;${ARG_CMD}")
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# Bad input: one line naming the file and the culprit, exit code 2.
koppla_cli_test(bad.malformed 2 CMD system run ${KOPPLA_HMF_DATA}/bad/malformed.hmf -o bad.csv
  ERR_REGEX "malformed.hmf:6: malformed XML")
koppla_cli_test(bad.unknown_type 2 CMD system run ${KOPPLA_HMF_DATA}/bad/unknown_type.hmf -o bad.csv
  ERR_REGEX "unknown_type.hmf:10: component 'Engine': unknown component type 'HydraulicWarpDrive'")
koppla_cli_test(bad.unknown_port 2 CMD system run ${KOPPLA_HMF_DATA}/bad/unknown_port.hmf -o bad.csv
  ERR_REGEX "unknown_port.hmf:12: component 'O' .*no port 'P7'")
koppla_cli_test(bad.unknown_parameter 2 CMD system run ${KOPPLA_HMF_DATA}/bad/unknown_parameter.hmf -o bad.csv
  ERR_REGEX "unknown_parameter.hmf:10: component 'O' .*no parameter 'Kq#Value'")
koppla_cli_test(bad.one_power_port 2 CMD system run ${KOPPLA_HMF_DATA}/bad/one_power_port.hmf -o bad.csv
  ERR_REGEX "one_power_port.hmf: .*O#P2.*nothing at its other end")
koppla_cli_test(bad.two_c_ports 2 CMD system run ${KOPPLA_HMF_DATA}/bad/two_c_ports.hmf -o bad.csv
  ERR_REGEX "two_c_ports.hmf: two C-type ports on one node: T1#P1 and T2#P1")
koppla_cli_test(bad.algebraic_loop 2 CMD system run ${KOPPLA_HMF_DATA}/bad/algebraic_loop.hmf -o bad.csv
  ERR_REGEX "algebraic_loop.hmf: algebraic loop among signal components: .*SignalUnitDelay")
koppla_cli_test(bad.nonfinite_parameter 2 CMD system run ${KOPPLA_HMF_DATA}/bad/nonfinite_parameter.hmf -o bad.csv
  ERR_REGEX "nonfinite_parameter.hmf:8: component 'T1' parameter 'p': .*not finite")
koppla_cli_test(bad.missing_reference 2 CMD system validate ${KOPPLA_HMF_DATA}/bad/missing_reference.hvc
  ERR_REGEX "no_such_reference.hvd: no such file")
koppla_cli_test(bad.missing_model 2 CMD system run ${KOPPLA_HMF_DATA}/no_such_model.hmf
  ERR_REGEX "no_such_model.hmf: no such file")
koppla_cli_test(bad.set_syntax 2 CMD system run ${KOPPLA_HMF_DATA}/divider.hmf --set p_hi -o bad.csv
  ERR_REGEX "expected NAME=VALUE")
koppla_cli_test(bad.option 2 CMD system run ${KOPPLA_HMF_DATA}/divider.hmf --no-such-option)

# Good input.
koppla_cli_test(run.divider 0 CMD system run ${KOPPLA_HMF_DATA}/divider.hmf -o divider.csv --summary divider.json
  OUT_REGEX "5000 steps, 7 components")
koppla_cli_test(run.divider_hopsan_format 0 CMD system run ${KOPPLA_HMF_DATA}/divider.hmf -o divider_hopsan.csv --format hopsan -q)
koppla_cli_test(validate.divider 0 CMD system validate ${KOPPLA_HMF_DATA}/divider.hvc OUT_REGEX "all variables pass")
koppla_cli_test(info.divider 0 CMD system info ${KOPPLA_HMF_DATA}/divider.hmf OUT_REGEX "Kc#Value")
koppla_cli_test(components 0 CMD system components OUT_REGEX "HydraulicVolumeMultiPort")

# Hopsan's own validation models with Hopsan's reference data (../shared/external).
foreach(case IN ITEMS
    "Example Models Validations/Bouncing Ball.hvc"
    "Example Models Validations/Position Servo.hvc"
    "Example Models Validations/Pressure Relief Valve Characteristics.hvc"
    "Component Test Validations/Hydraulic22ValveTest.hvc"
    "Component Test Validations/Hydraulic33ValveTest.hvc"
    "Component Test Validations/Hydraulic43ValveTest.hvc")
  get_filename_component(stem "${case}" NAME_WE)
  string(REPLACE " " "_" stem "${stem}")
  koppla_cli_test(hopsan_validation.${stem} 0 CMD system validate "${KOPPLA_VALIDATION}/${case}"
    OUT_REGEX "all variables pass")
endforeach()

# The percussion unit's models against the paper's facts.
koppla_add_test(koppla_percussion_tests
  SOURCES PercussionModelTest.cpp
  DEPENDS koppla::hmf koppla_test_support)
