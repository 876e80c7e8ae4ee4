# CLI-level tests: the koppla binary on good and bad input.
set(KOPPLA_HMF_DATA ${PROJECT_SOURCE_DIR}/tests/data/hmf)
set(KOPPLA_VALIDATION ${KOPPLA_SHARED_DIR}/external/hopsan-validation)

# koppla_cli_test(name exit CMD ... [ERR_REGEX re] [OUT_REGEX re] [REQUIRES path...]): REQUIRES
# lists data from outside the repository; without it the test is skipped (not passed).
function(koppla_cli_test name exit)
  cmake_parse_arguments(ARG "" "ERR_REGEX;OUT_REGEX" "CMD;REQUIRES" ${ARGN})
  set(defs -DEXIT=${exit})
  if(ARG_REQUIRES)
    string(REPLACE ";" "|" requires "${ARG_REQUIRES}")
    list(APPEND defs "-DREQUIRES=${requires}")
  endif()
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
  if(ARG_REQUIRES)
    set_tests_properties(cli.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "KOPPLA_TEST_SKIPPED: ")
  endif()
endfunction()

# Bad input: one line naming the file and the culprit, exit code 2.
koppla_cli_test(bad.malformed 2 CMD system run ${KOPPLA_HMF_DATA}/bad/malformed.hmf -o bad.csv
  ERR_REGEX "malformed.hmf:6: malformed XML")
koppla_cli_test(bad.unknown_type 2 CMD system run ${KOPPLA_HMF_DATA}/bad/unknown_type.hmf -o bad.csv
  ERR_REGEX "unknown_type.hmf:10: component 'Engine': unknown component type 'HydraulicWarpDrive'")
# Every missing type at once, each with its first use (the subsystem's too), on one line.
koppla_cli_test(bad.unknown_types 2 CMD system info ${KOPPLA_HMF_DATA}/bad/unknown_types.hmf
  ERR_REGEX "unknown_types.hmf:8: component 'Engine': unknown component type 'HydraulicWarpDrive'; 2 more unknown types: 'HydraulicFluxCapacitor' \\(.*unknown_types.hmf:14, component 'Flux'\\), 'SignalTeleporter' \\(.*unknown_types.hmf:19, component 'Beam'\\)$")
koppla_cli_test(bad.unknown_port 2 CMD system run ${KOPPLA_HMF_DATA}/bad/unknown_port.hmf -o bad.csv
  ERR_REGEX "unknown_port.hmf:12: component 'O' .*no port 'P7'")
# A parameter the component lacks is a warning, as in Hopsan ("Failed to set parameter"), and the
# model runs; on the command line (--set) it is an error.
koppla_cli_test(bad.unknown_parameter 0 CMD system run ${KOPPLA_HMF_DATA}/bad/unknown_parameter.hmf -o bad.csv
  ERR_REGEX "warning: .*unknown_parameter.hmf:10: component 'O' .*no parameter 'Kq#Value'; ignored, as Hopsan does")
koppla_cli_test(bad.unknown_parameter_set 2 CMD system run ${KOPPLA_HMF_DATA}/divider.hmf -o bad.csv
  --set "In#Kq=1"
  ERR_REGEX "In#Kq.*no parameter 'Kq'")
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
# Grouped by domain with counts, and a total that adds them up.
koppla_cli_test(components.brief 0 CMD system components --brief
  OUT_REGEX "^Hydraulic \\([0-9]+ component types\\)\n  Hydraulic22DirectionalCheckValve .*\nMechanic \\([0-9]+ component types\\).*\nSignal \\([0-9]+ component types\\).*SignalDisplay .*\\(no-op\\).*\n[0-9]+ component types \\(Hydraulic [0-9]+, Mechanic [0-9]+, Signal [0-9]+, Electric [0-9]+, Connectivity [0-9]+\\)\n$")

# Hopsan's own validation models with Hopsan's reference data (../shared/external, not in the
# repository: skipped where it is absent).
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
    OUT_REGEX "all variables pass" REQUIRES "${KOPPLA_VALIDATION}/${case}")
endforeach()

# The percussion unit's models against the paper's facts.
koppla_add_test(koppla_percussion_tests
  SOURCES PercussionModelTest.cpp
  DEPENDS koppla::hmf koppla_test_support)
koppla_add_test(koppla_percussion_case1_tests
  SOURCES PercussionCase1Test.cpp PercussionImpactTest.cpp
  DEPENDS koppla::gmsh koppla::dyna koppla::fe koppla::fe_output pugixml::pugixml koppla_test_support)

# koppla analyze and system converge. The fixtures in tests/data/analysis are closed-form signals
# (formulas in generate.py there): a 23 Hz sine of 0.08 m stroke sampled every 0.1 ms, whose rising
# mid-level crossings at (k + 1/4)/23 s, k = 0..6, make 6 cycles, and six symmetric triangular
# pressure peaks, 40 MPa on 0.1 MPa, 1 ms full width at half height, which run B repeats
# (k + 1) * 10 us later. The sampled stroke is within 2 * 0.04 (1 - cos(pi 23 1e-4)) = 8.4e-6 m
# of 0.08 m.
set(KOPPLA_ANALYSIS_DATA ${PROJECT_SOURCE_DIR}/tests/data/analysis)
koppla_cli_test(analyze.cycles 0 CMD analyze cycles ${KOPPLA_ANALYSIS_DATA}/hammer_a.csv
  --signal "Piston#P1#x" --json cycles.json
  OUT_REGEX "over cycles 3 to 6 \\(4 cycles\\):\n  frequency +23\\.0000 Hz.*\n  stroke +0\\.0799[89]")
koppla_cli_test(analyze.cycles_skip0 0 CMD analyze cycles ${KOPPLA_ANALYSIS_DATA}/hammer_a.csv
  --signal "Piston#P1#x" --skip 0 OUT_REGEX "over cycles 1 to 6 \\(6 cycles\\)")
koppla_cli_test(analyze.peaks 0 CMD analyze peaks ${KOPPLA_ANALYSIS_DATA}/hammer_a.csv
  --signal "CavityA#P1#p" --json peaks.json
  OUT_REGEX "baseline 100000 .*\n    6 +0\\.237500 +4\\.01e\\+07 +4e\\+07 +0\\.001 +0\\.237000 +0\\.238000\n")
koppla_cli_test(analyze.peaks_above 0 CMD analyze peaks ${KOPPLA_ANALYSIS_DATA}/hammer_a.csv
  --signal "CavityA#P1#p" --above 5e7 OUT_REGEX "no peaks above 5e\\+07")
koppla_cli_test(analyze.compare_peaks 0 CMD analyze compare ${KOPPLA_ANALYSIS_DATA}/hammer_a.csv
  ${KOPPLA_ANALYSIS_DATA}/hammer_b.csv --signal "CavityA#P1#p" --json compare.json
  OUT_REGEX "matched 6 events.*largest shift +60\\.000 us at event 6.*first, second-last 10\\.000 us, 50\\.000 us")
# Run B's piston lags by 1.7 ms: every cycle event shifts by that (chord error < 0.01 us).
koppla_cli_test(analyze.compare_cycles 0 CMD analyze compare ${KOPPLA_ANALYSIS_DATA}/hammer_a.csv
  ${KOPPLA_ANALYSIS_DATA}/hammer_b.csv --signal "Piston#P1#x" --events cycles
  OUT_REGEX "matched 7 events.*largest shift +(1700\\.0|1699\\.99)")
koppla_cli_test(analyze.bad.missing_column 2 CMD analyze compare ${KOPPLA_ANALYSIS_DATA}/hammer_a.csv
  ${KOPPLA_ANALYSIS_DATA}/hammer_b.csv --signal "Valve#P1#x"
  ERR_REGEX "hammer_b.csv: no column named 'Valve#P1#x'")
koppla_cli_test(analyze.bad.not_numeric 2 CMD analyze peaks ${KOPPLA_ANALYSIS_DATA}/not_numeric.csv
  --signal "P#p" ERR_REGEX "not_numeric.csv:3: expected numbers, found '0.1,abc'")
koppla_cli_test(analyze.bad.missing_file 2 CMD analyze cycles ${KOPPLA_ANALYSIS_DATA}/no_such.csv
  --signal "Piston#P1#x" ERR_REGEX "no_such.csv: no such file")
koppla_cli_test(analyze.bad.too_few_cycles 2 CMD analyze cycles ${KOPPLA_ANALYSIS_DATA}/hammer_a.csv
  --signal "Piston#P1#x" --skip 6
  ERR_REGEX "hammer_a.csv: signal 'Piston#P1#x': 6 complete cycle\\(s\\) .* first 6 are skipped")
koppla_cli_test(analyze.bad.hysteresis 2 CMD analyze cycles ${KOPPLA_ANALYSIS_DATA}/hammer_a.csv
  --signal "Piston#P1#x" --hysteresis 0.7 ERR_REGEX "--hysteresis: expected a fraction")
# The divider's pressure p(t) = p_inf + (p0 - p_inf) exp(-t/tau), p0 = 1e5, p_inf = 5.5e5 Pa,
# tau = 5 ms, has an RMS over its 25 ms of 473726 Pa (closed form); a first-order scheme with
# T / tau = 2e-4 is within 0.1 % of it (the regex: 473300 ... 474199). Any two runs agree within
# 50 %, so the loose tolerance converges at the first decade, and none agree to 1e-9.
koppla_cli_test(converge.divider 0 CMD system converge ${KOPPLA_HMF_DATA}/divider.hmf --signal p_volume
  --from 1e-4 --to 1e-6 --tolerance 0.5 --json converge.json
  OUT_REGEX "\n  6 +1e-06 +47(3[3-9]|4[01])[0-9][0-9]\\.[0-9]+ .*converged at i = 4:")
koppla_cli_test(converge.divider_not_converged 1 CMD system converge ${KOPPLA_HMF_DATA}/divider.hmf
  --signal "Divider$Sensor#out#Value" --from 1e-4 --to 1e-5 --tolerance 1e-9 OUT_REGEX "not converged")
koppla_cli_test(converge.bad.decade 2 CMD system converge ${KOPPLA_HMF_DATA}/divider.hmf
  --signal p_volume --from 2e-4 --to 1e-6 ERR_REGEX "--from: expected a power of ten")
koppla_cli_test(converge.bad.signal 2 CMD system converge ${KOPPLA_HMF_DATA}/divider.hmf
  --signal "No#Such#Value" --from 1e-4 --to 1e-5
  ERR_REGEX "divider.hmf: --signal: the model has no variable 'No#Such#Value'")

# koppla fe check|run on the decks of tests/data/fe (written by generate.py there; each deck's
# header comment has the hand calculation the test checks). The output folders are checked by
# fe_outputs.py (Python standard library only).
set(KOPPLA_FE_DATA ${PROJECT_SOURCE_DIR}/tests/data/fe)
# bar_check.k: element 4 is 5 mm long: L/c = 0.005 / 6000.98 = 8.33197e-7 s, x 0.9 = 7.49878e-7.
koppla_cli_test(fe.check.bar 0 CMD fe check ${KOPPLA_FE_DATA}/bar_check.k --json fe_check.json
  OUT_REGEX "time step   7\\.4987[78]e-07 s = TSSFAC 0\\.9 x min L/c 8\\.33197e-07 s\n[^\n]*\n[^\n]*\n +4 +1 +0\\.005 +6000\\.98 +8\\.33197e-07  [^\n]*bar_check.k:64\n.*max 2 \\(element 4\\).*mass        0\\.090275 kg, centre \\(-0\\.00858696,")
set_tests_properties(cli.fe.check.bar PROPERTIES FIXTURES_SETUP fe_check_json)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.fe.check.bar.json
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fe_outputs.py checkjson fe_check.json
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.fe.check.bar.json PROPERTIES FIXTURES_REQUIRED fe_check_json)
# wave_bar.k: 1 mm cubes, nu = 0: L/c = 1e-3 / 5172.19 = 1.93342e-7 s, x 0.9 = 1.74007e-7 s.
koppla_cli_test(fe.check.wave_bar 0 CMD fe check ${KOPPLA_FE_DATA}/wave_bar.k
  OUT_REGEX "time step   1\\.74007e-07 s = TSSFAC 0\\.9 x min L/c 1\\.93342e-07 s")
# An inverted element: fe check reports it (exit 1), fe run refuses the deck at its card (exit 2).
koppla_cli_test(fe.check.inverted 1 CMD fe check ${KOPPLA_FE_DATA}/bad/inverted.k
  OUT_REGEX "1 inverted \\(elements 3\\)\n +element 3 at [^\n]*inverted.k:34\n")
# Bad input: one line naming file:line, the keyword and the field.
koppla_cli_test(fe.bad.field_width 2 CMD fe check ${KOPPLA_FE_DATA}/bad/field_width.k
  ERR_REGEX "field_width.k:13: .*columns 21-30.*\\*MAT_ELASTIC, field E\\)")
koppla_cli_test(fe.bad.missing_node 2 CMD fe check ${KOPPLA_FE_DATA}/bad/missing_node.k
  ERR_REGEX "missing_node.k:33: element 2 references node 999.*field N7\\)")
koppla_cli_test(fe.bad.missing_part 2 CMD fe check ${KOPPLA_FE_DATA}/bad/missing_part.k
  ERR_REGEX "missing_part.k:34: element 3 references part 7.*field PID\\)")
koppla_cli_test(fe.bad.unknown_section 2 CMD fe check ${KOPPLA_FE_DATA}/bad/unknown_section.k
  ERR_REGEX "unknown_section.k:9: part 1 references section 5.*field SECID\\)")
koppla_cli_test(fe.bad.unsorted_curve 2 CMD fe check ${KOPPLA_FE_DATA}/bad/unsorted_curve.k
  ERR_REGEX "unsorted_curve.k:18: curve 1: abscissa 1e-05 is below the previous one.*field A1\\)")
koppla_cli_test(fe.check.unknown_keyword 0 CMD fe check ${KOPPLA_FE_DATA}/bad/unknown_keyword.k
  OUT_REGEX "skipped     \\*DATABASE_BNDOUT")
koppla_cli_test(fe.bad.strict 2 CMD fe check ${KOPPLA_FE_DATA}/bad/unknown_keyword.k --strict
  ERR_REGEX "unknown_keyword.k:[0-9]+: .*\\*DATABASE_BNDOUT")
koppla_cli_test(fe.bad.missing_deck 2 CMD fe check ${KOPPLA_FE_DATA}/no_such_deck.k
  ERR_REGEX "no_such_deck.k: no such file")

koppla_cli_test(fe.run.wave_bar 0 CMD fe run ${KOPPLA_FE_DATA}/wave_bar.k -o fe_wave_bar
  OUT_REGEX "404 nodes, 100 elements")
set_tests_properties(cli.fe.run.wave_bar PROPERTIES FIXTURES_SETUP fe_wave_bar)
# --end-time 10 us: nodout/elout at 0, 0.5, ..., 10 us (21 x 3 rows), glstat at 0, 5, 10 us,
# the .vtu at 0 and at the final state (the d3plot DT, 20 us, is not reached).
koppla_cli_test(fe.run.end_time 0 CMD fe run ${KOPPLA_FE_DATA}/wave_bar.k -o fe_end_time
  --end-time 1e-5 --threads 2 OUT_REGEX "run         1\\.0[0-9]*e-05 s in [0-9]+ cycles.*2 thread")
set_tests_properties(cli.fe.run.end_time PROPERTIES FIXTURES_SETUP fe_end_time)
koppla_cli_test(fe.run.wave_bar_elform2 0 CMD fe run ${KOPPLA_FE_DATA}/wave_bar_elform2.k
  -o fe_wave_bar_elform2 -q)
set_tests_properties(cli.fe.run.wave_bar_elform2 PROPERTIES FIXTURES_SETUP fe_wave_bar_elform2)
koppla_cli_test(fe.run.inverted 2 CMD fe run ${KOPPLA_FE_DATA}/bad/inverted.k -o fe_inverted
  ERR_REGEX "inverted.k:34: element 3 is inverted .*field N1\\)")
koppla_cli_test(fe.run.tssfac 2 CMD fe run ${KOPPLA_FE_DATA}/bad/tssfac.k -o fe_bad
  ERR_REGEX "tssfac.k: \\*CONTROL_TIMESTEP: TSSFAC 5 > 1")
koppla_cli_test(fe.run.missing_node 2 CMD fe run ${KOPPLA_FE_DATA}/bad/missing_node.k -o fe_bad
  ERR_REGEX "missing_node.k:33: element 2 references node 999")
koppla_cli_test(fe.run.instability 2 CMD fe run ${KOPPLA_FE_DATA}/instability.k -o fe_instability
  ERR_REGEX "instability.k:[0-9]+: .*instability at t = .* s, cycle [0-9]+: element 20 ")
set_tests_properties(cli.fe.run.instability PROPERTIES FIXTURES_SETUP fe_instability)
koppla_cli_test(fe.run.bad_threads 2 CMD fe run ${KOPPLA_FE_DATA}/wave_bar.k -o fe_bad --threads 0
  ERR_REGEX "--threads: expected a positive number")
set(fe_outputs ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fe_outputs.py)
# wave_bar.k: nodout/elout every 0.5 us to 60 us: 121 x 3 rows; glstat every 5 us: 13;
# d3plot every 20 us: 4 files.
add_test(NAME cli.fe.run.wave_bar.counts COMMAND ${fe_outputs} counts fe_wave_bar 363 363 13 4
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.fe.run.wave_bar.vtu COMMAND ${fe_outputs} vtu fe_wave_bar 404 100
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.fe.run.wave_bar.theory COMMAND ${fe_outputs} wave fe_wave_bar
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.fe.run.wave_bar_elform2.theory COMMAND ${fe_outputs} wave fe_wave_bar_elform2
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.fe.run.wave_bar_elform2.theory PROPERTIES FIXTURES_REQUIRED fe_wave_bar_elform2)
add_test(NAME cli.fe.run.instability.kept COMMAND ${fe_outputs} kept fe_instability
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.fe.run.wave_bar.counts cli.fe.run.wave_bar.vtu
  cli.fe.run.wave_bar.theory PROPERTIES FIXTURES_REQUIRED fe_wave_bar)
set_tests_properties(cli.fe.run.instability.kept PROPERTIES FIXTURES_REQUIRED fe_instability)
add_test(NAME cli.fe.run.end_time.counts COMMAND ${fe_outputs} counts fe_end_time 63 63 3 2
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.fe.run.end_time.counts PROPERTIES FIXTURES_REQUIRED fe_end_time)
# --reproducible: the threads' partitions stay as first cut, so two runs on 2 threads write the
# same numbers (impact.k: contact, whose onset is sensitive to round-off).
foreach(run a b)
  koppla_cli_test(fe.run.reproducible_${run} 0 CMD fe run ${KOPPLA_FE_DATA}/impact.k
    -o fe_reproducible_${run} --threads 2 --reproducible -q)
  # RUN_SERIAL: two 2-thread runs side by side on 2 cores spin at their barriers for seconds
  set_tests_properties(cli.fe.run.reproducible_${run} PROPERTIES FIXTURES_SETUP fe_reproducible
    RUN_SERIAL TRUE)
endforeach()
add_test(NAME cli.fe.run.reproducible.same COMMAND ${fe_outputs} same fe_reproducible_a
  fe_reproducible_b WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.fe.run.reproducible.same PROPERTIES FIXTURES_REQUIRED fe_reproducible)
# A signal stops a long run after the step it is in: exit 130/143, every output complete, the
# summary "interrupted" at the time reached (stop_signal.py; long_bar.k runs 10 s of a wave bar,
# divider.hmf 1000 s at 5 us, both minutes long).
set(stop_signal ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stop_signal.py $<TARGET_FILE:koppla>)
add_test(NAME cli.fe.run.sigterm COMMAND ${stop_signal} TERM fe ${KOPPLA_FE_DATA}/long_bar.k fe_sigterm
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.fe.run.sigint COMMAND ${stop_signal} INT fe ${KOPPLA_FE_DATA}/long_bar.k fe_sigint
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.system.run.sigterm COMMAND ${stop_signal} TERM system ${KOPPLA_HMF_DATA}/divider.hmf
  system_sigterm.csv --stop 1000 --samples 100001
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.system.run.sigint COMMAND ${stop_signal} INT system ${KOPPLA_HMF_DATA}/divider.hmf
  system_sigint.csv --stop 1000 --samples 100001
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# A state that leaves the finite numbers stops the run at that logged sample: what was logged is
# written (10 samples, 0 to 9 ms, the last with the inf), the summary says "failed" and why.
koppla_cli_test(system.run.overflow 2 CMD system run ${KOPPLA_HMF_DATA}/bad/overflow.hmf -o overflow.csv
  ERR_REGEX "overflow.hmf: the simulation became unstable: Square#out#Value is inf at t = 0.009")
set_tests_properties(cli.system.run.overflow PROPERTIES FIXTURES_SETUP system_overflow)
add_test(NAME cli.system.run.overflow.kept COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/stop_signal.py - - ended overflow.csv failed 10
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.system.run.overflow.kept PROPERTIES FIXTURES_REQUIRED system_overflow)

# impact.k: two equal bars through *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE against 1D theory
# (stress rho c0 v / 2, compression 2 (L - x) / c0, the striker at rest, energy).
koppla_cli_test(fe.run.impact 0 CMD fe run ${KOPPLA_FE_DATA}/impact.k -o fe_impact
  OUT_REGEX "808 nodes, 200 elements")
set_tests_properties(cli.fe.run.impact PROPERTIES FIXTURES_SETUP fe_impact)
add_test(NAME cli.fe.run.impact.theory COMMAND ${fe_outputs} impact fe_impact
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.fe.run.impact.theory PROPERTIES FIXTURES_REQUIRED fe_impact)

# koppla fe mesh on the Gmsh models of tests/data/gmsh (docs/gmsh.md): box.geo (0.1 x 0.05 x
# 0.02 m, 5 x 4 x 2 hexahedra) converted, included by a deck with steel, checked (mass 0.785 kg,
# the sets' areas and area vectors: fe_outputs.py meshjson); --set; the revolved annular quarter
# (hexahedra only); a hexahedral and a tetrahedral part; every bad input.
set(KOPPLA_GMSH_DATA ${PROJECT_SOURCE_DIR}/tests/data/gmsh)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fe_mesh_box_main.k
  "*KEYWORD\n*INCLUDE\nfe_mesh_box.k\n*SECTION_SOLID\n1,1\n*MAT_ELASTIC\n1,7850,2.1e11,0.3\n*END\n")
koppla_cli_test(fe.mesh.box 0 CMD fe mesh ${KOPPLA_GMSH_DATA}/box.geo -o fe_mesh_box.k --json fe_mesh_box.json
  OUT_REGEX "deck +fe_mesh_box.k: 90 nodes, 40 elements \\(40 hexahedra, 0 tetrahedra\\)\n.*\n +1 block +40 +0\n.*\n +11 skin +76 +78\n +12 x = Lx +8 +15\n +13 bottom +20 +30\nnode sets\n.*\n +21 z axis edge +1 +3\n +31 origin +0 +1\n$")
set_tests_properties(cli.fe.mesh.box PROPERTIES FIXTURES_SETUP fe_mesh_box)
koppla_cli_test(fe.mesh.box.check 0 CMD fe check fe_mesh_box_main.k --json fe_mesh_box_check.json
  OUT_REGEX "mass        0\\.785 kg.*\n +11 skin +76 +0\\.016 .*\n +12 x = Lx +8 +0\\.001 +0\\.001 +-?0 +-?0\n")
set_tests_properties(cli.fe.mesh.box.check PROPERTIES FIXTURES_REQUIRED fe_mesh_box
  FIXTURES_SETUP fe_mesh_box_check)
add_test(NAME cli.fe.mesh.box.json
  COMMAND ${fe_outputs} meshjson fe_mesh_box.json fe_mesh_box_check.json
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.fe.mesh.box.json PROPERTIES FIXTURES_REQUIRED "fe_mesh_box;fe_mesh_box_check")
koppla_cli_test(fe.mesh.set 0 CMD fe mesh ${KOPPLA_GMSH_DATA}/box.geo -o fe_mesh_set.k --set nx=2 --set Lx=0.2
  OUT_REGEX "45 nodes, 16 elements")
koppla_cli_test(fe.mesh.annulus 0 CMD fe mesh ${KOPPLA_GMSH_DATA}/annulus_quarter.geo -o fe_mesh_annulus.k
  OUT_REGEX "455 nodes, 288 elements \\(288 hexahedra, 0 tetrahedra\\)")
koppla_cli_test(fe.mesh.mixed 0 CMD fe mesh ${KOPPLA_GMSH_DATA}/mixed.geo -o fe_mesh_mixed.k
  OUT_REGEX "\n +1 hex box +27 +0\n +2 tet box +0 +[1-9][0-9]+\n")
koppla_cli_test(fe.mesh.bad.no_volume_group 2 CMD fe mesh ${KOPPLA_GMSH_DATA}/no_volume_group.geo -o bad.k
  ERR_REGEX "no_volume_group.geo: no 3D physical group")
koppla_cli_test(fe.mesh.bad.unknown_parameter 2 CMD fe mesh ${KOPPLA_GMSH_DATA}/box.geo -o bad.k --set Lq=1
  ERR_REGEX "box.geo: --set Lq: the .geo defines no parameter Lq .*it defines Lx, Ly, Lz, nx\n$")
koppla_cli_test(fe.mesh.bad.set_syntax 2 CMD fe mesh ${KOPPLA_GMSH_DATA}/box.geo -o bad.k --set Lx
  ERR_REGEX "--set 'Lx': expected NAME=VALUE")
koppla_cli_test(fe.mesh.bad.prisms 2 CMD fe mesh ${KOPPLA_GMSH_DATA}/prisms.geo -o bad.k
  ERR_REGEX "prisms.geo: unsupported element type Prism 6 \\(Gmsh type 6\\) in physical volume 'wedge' \\(tag 7\\)")
koppla_cli_test(fe.mesh.bad.second_order 2 CMD fe mesh ${KOPPLA_GMSH_DATA}/second_order.geo -o bad.k
  ERR_REGEX "second_order.geo: unsupported element type Tetrahedron 10 \\(Gmsh type 11\\).*Mesh.ElementOrder = 1")
koppla_cli_test(fe.mesh.bad.inverted 2 CMD fe mesh ${KOPPLA_GMSH_DATA}/inverted.msh -o bad.k
  ERR_REGEX "inverted.msh: element 1 \\(Hexahedron 8, nodes 5 6 7 8 1 2 3 4\\) in physical volume 'flipped' \\(tag 1\\) \\(volume 1\\) is inverted")
koppla_cli_test(fe.mesh.bad.not_a_mesh 2 CMD fe mesh ${KOPPLA_GMSH_DATA}/not_a_mesh.msh -o bad.k
  ERR_REGEX "not_a_mesh.msh: Gmsh could not read the .msh file: ")
koppla_cli_test(fe.mesh.bad.syntax_error 2 CMD fe mesh ${KOPPLA_GMSH_DATA}/syntax_error.geo -o bad.k
  ERR_REGEX "syntax_error.geo: Gmsh could not read the .geo file: .*syntax error")
koppla_cli_test(fe.mesh.bad.missing_file 2 CMD fe mesh ${KOPPLA_GMSH_DATA}/no_such_model.geo -o bad.k
  ERR_REGEX "no_such_model.geo: no such file")

# The co-simulation on the command line (docs/theory/cosim.md): the generator, koppla's check of
# the FMU (no server: the initialization fails naming host and port), a whole coupled run in the
# folder form (a copy of the piston case: the FMU is generated beside the model), bad input.
set(KOPPLA_COSIM_DATA ${PROJECT_SOURCE_DIR}/tests/data/cosim)
file(COPY ${KOPPLA_COSIM_DATA}/piston.k ${KOPPLA_COSIM_DATA}/piston_cosim.k ${KOPPLA_COSIM_DATA}/piston_cosim.hmf
  DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/cosim_case)
koppla_cli_test(cosim.fmu 0 CMD cosim fmu ${KOPPLA_COSIM_DATA}/piston_cosim.k -o cosim_link.fmu
  OUT_REGEX "21 variables: 2 hydraulic, 1 mechanical")
koppla_cli_test(cosim.fmu_check_without_server 1 CMD fmu check cosim_link.fmu --set port=1 --set timeout=0.5
  OUT_REGEX "rules +ok .*initialize +FAILED .*cannot connect to 127.0.0.1:1 within 0.5 s")
set_tests_properties(cli.cosim.fmu PROPERTIES FIXTURES_SETUP cosim_fmu)
set_tests_properties(cli.cosim.fmu_check_without_server PROPERTIES FIXTURES_REQUIRED cosim_fmu)
koppla_cli_test(cosim.run_folder 0 CMD cosim run cosim_case -o cosim_out
  OUT_REGEX "2000 steps of 1e-05 s")
# A signal during a coupled run: the system side stops after its step and says BYE, so both
# sides end with their output complete (stop_signal.py cosim; --stop 100: minutes of steps).
file(COPY ${KOPPLA_COSIM_DATA}/piston.k ${KOPPLA_COSIM_DATA}/piston_cosim.k ${KOPPLA_COSIM_DATA}/piston_cosim.hmf
  DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/cosim_case_signal)
add_test(NAME cli.cosim.run.sigterm COMMAND ${stop_signal} TERM cosim cosim_case_signal cosim_sigterm --stop 100
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
koppla_cli_test(cosim.bad_port_name 2 CMD cosim fmu ${KOPPLA_COSIM_DATA}/bad_port_name.k -o bad.fmu
  ERR_REGEX "bad_port_name.k:5: port name '2nd_cavity'")
koppla_cli_test(cosim.bad_reference 2 CMD cosim serve ${KOPPLA_COSIM_DATA}/piston.k --config ${KOPPLA_COSIM_DATA}/bad_reference.k
  -o bad_reference --timeout 1
  ERR_REGEX "bad_reference.k:5: port 'A': .*segment set 9 does not exist")
koppla_cli_test(fe.check_rigid_model 0 CMD fe check ${KOPPLA_COSIM_DATA}/piston.k
  OUT_REGEX "time step +nothing limits it")

# Hopsan's whole validation suite, from a Hopsan checkout: -DKOPPLA_HOPSAN_MODELS=PATH to its
# Models/ folder. `ctest -L hopsan` (or the target check_hopsan) runs the 36 cases; without the
# option one test says how to get them, as a skip.
set(KOPPLA_HOPSAN_MODELS "" CACHE PATH "Hopsan's Models/ folder (runs its 36 validation cases)")
set(KOPPLA_HOPSAN_CASES
  "Component Test Validations/CylinderBlockTest.hvc"
  "Component Test Validations/ElectricGroundTest.hvc"
  "Component Test Validations/Hydraulic22DirectionalCheckValve.hvc"
  "Component Test Validations/Hydraulic22OnOffValveTest.hvc"
  "Component Test Validations/Hydraulic22ValveTest.hvc"
  "Component Test Validations/Hydraulic32OnOffValveTest.hvc"
  "Component Test Validations/Hydraulic33ValveTest.hvc"
  "Component Test Validations/Hydraulic42OnOffValveTest.hvc"
  "Component Test Validations/Hydraulic43LoadSensingValveTest.hvc"
  "Component Test Validations/Hydraulic43ValveTest.hvc"
  "Component Test Validations/HydraulicAckumulatorTest.hvc"
  "Component Test Validations/HydraulicCylinderBlockTest.hvc"
  "Component Test Validations/HydraulicCylinderQTest.hvc"
  "Component Test Validations/HydraulicCylinderQTest2.hvc"
  "Component Test Validations/HydraulicFixedDisplacementMotorQ.hvc"
  "Component Test Validations/HydraulicFixedDisplacementPumpTest.hvc"
  "Component Test Validations/HydraulicFourChamberPistonTest.hvc"
  "Component Test Validations/HydraulicLineTest.hvc"
  "Component Test Validations/HydraulicMachineCTest.hvc"
  "Component Test Validations/HydraulicOpenCentreValveTest.hvc"
  "Component Test Validations/HydraulicPilotControlledCheckValve.hvc"
  "Component Test Validations/HydraulicValvePlate.hvc"
  "Component Test Validations/HydraulicVariableDisplacementMotorQ.hvc"
  "Component Test Validations/HydraulicVariableDisplacementPumpTest.hvc"
  "Component Test Validations/Variable Pump with Pressure Control.hvc"
  "Example Models Validations/Bouncing Ball.hvc"
  "Example Models Validations/Dynamic Pressure Feedback.hvc"
  "Example Models Validations/Electric Capacitances & Resistors.hvc"
  "Example Models Validations/Hydrostatic Transmission.hvc"
  "Example Models Validations/In-Line Axial Piston Machine.hvc"
  "Example Models Validations/Load Sensing System.hvc"
  "Example Models Validations/Open Centre System.hvc"
  "Example Models Validations/Position Servo.hvc"
  "Example Models Validations/Pressure Controlled Pump Simple.hvc"
  "Example Models Validations/Pressure Relief Valve Characteristics.hvc"
  "Example Models Validations/Sub System Example.hvc")
if(KOPPLA_HOPSAN_MODELS)
  set(hopsan_tests "")
  foreach(case IN LISTS KOPPLA_HOPSAN_CASES)
    get_filename_component(stem "${case}" NAME_WE)
    string(REGEX REPLACE "[^A-Za-z0-9_]+" "_" stem "${stem}")
    koppla_cli_test(hopsan.${stem} 0 CMD system validate "${KOPPLA_HOPSAN_MODELS}/${case}"
      OUT_REGEX "all variables pass" REQUIRES "${KOPPLA_HOPSAN_MODELS}/${case}")
    set_tests_properties(cli.hopsan.${stem} PROPERTIES LABELS hopsan)
  endforeach()
else()
  add_test(NAME cli.hopsan.suite COMMAND ${CMAKE_COMMAND} -E echo
    "KOPPLA_TEST_SKIPPED: Hopsan's validation suite needs -DKOPPLA_HOPSAN_MODELS=PATH to the Models/ folder of a Hopsan checkout")
  set_tests_properties(cli.hopsan.suite PROPERTIES LABELS hopsan
    SKIP_REGULAR_EXPRESSION "KOPPLA_TEST_SKIPPED: ")
endif()
add_custom_target(check_hopsan
  COMMAND ${CMAKE_CTEST_COMMAND} -L hopsan --output-on-failure -j 2
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DEPENDS koppla
  COMMENT "Hopsan's validation suite (KOPPLA_HOPSAN_MODELS=${KOPPLA_HOPSAN_MODELS})"
  USES_TERMINAL)
