# koppla report: pages written from the fixtures of tests/data/report, each opened in headless
# Chromium by check_report.mjs (playwright-core from web/node_modules, Debian's chromium), and the
# command's bad input. Both programs come from tools/install-deps.
find_program(KOPPLA_NODE node)
find_program(KOPPLA_CHROMIUM chromium)
if(NOT KOPPLA_NODE OR NOT KOPPLA_CHROMIUM OR NOT EXISTS ${PROJECT_SOURCE_DIR}/web/node_modules/playwright-core)
  message(FATAL_ERROR "the koppla report tests need node, chromium and web/node_modules/playwright-core: "
                      "run tools/install-deps")
endif()
set(KOPPLA_REPORT_DATA ${PROJECT_SOURCE_DIR}/tests/data/report)
set(KOPPLA_EXPECT_EXIT ${PROJECT_SOURCE_DIR}/tests/integration/ExpectExit.cmake)

# koppla_report_cli_test(<name> <exit> CMD <koppla arguments> [ERR_REGEX r] [OUT_REGEX r])
function(koppla_report_cli_test name exit)
  cmake_parse_arguments(ARG "" "ERR_REGEX;OUT_REGEX" "CMD" ${ARGN})
  set(defs -DEXIT=${exit})
  if(ARG_ERR_REGEX)
    list(APPEND defs "-DERR_REGEX=${ARG_ERR_REGEX}")
  endif()
  if(ARG_OUT_REGEX)
    list(APPEND defs "-DOUT_REGEX=${ARG_OUT_REGEX}")
  endif()
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:koppla>;${ARG_CMD}")
  add_test(NAME cli.report.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs} -P ${KOPPLA_EXPECT_EXIT}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# koppla_report_page_test(<scenario> CMD <koppla report arguments> [ERR_REGEX r]): writes
# <scenario>.html (test cli.report.<scenario>), then checks it in Chromium (report.<scenario>),
# leaving a full-page screenshot <scenario>.png beside it.
function(koppla_report_page_test scenario)
  cmake_parse_arguments(ARG "" "ERR_REGEX" "CMD" ${ARGN})
  set(extra "")
  if(ARG_ERR_REGEX)
    set(extra ERR_REGEX "${ARG_ERR_REGEX}")
  endif()
  koppla_report_cli_test(${scenario} 0 CMD report ${ARG_CMD} -o ${scenario}.html --summary ${scenario}.json
    OUT_REGEX "report +${scenario}.html" ${extra})
  set_tests_properties(cli.report.${scenario} PROPERTIES FIXTURES_SETUP report_${scenario})
  add_test(NAME report.${scenario}
    COMMAND ${KOPPLA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.mjs --page ${scenario}.html
            --scenario ${scenario} --data ${KOPPLA_REPORT_DATA} --web ${PROJECT_SOURCE_DIR}/web
            --chromium ${KOPPLA_CHROMIUM} --screenshot ${scenario}.png
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(report.${scenario} PROPERTIES FIXTURES_REQUIRED report_${scenario} TIMEOUT 120
    FAIL_REGULAR_EXPRESSION "FAIL ")
endfunction()

# The defaults (the paper's Figure 7 signals), one file.
koppla_report_page_test(single CMD ${KOPPLA_REPORT_DATA}/reference.csv)
# Units from the column names, a title that needs escaping.
koppla_report_page_test(units CMD ${KOPPLA_REPORT_DATA}/reference.csv --signal "Piston#P1#Velocity"
  --signal "Orifice#P1#Flow" --title "Units <check> & co")
# Reference vs co-simulation: two files on their own time bases; cosim.csv lacks p_C (a warning).
koppla_report_page_test(overlay CMD ${KOPPLA_REPORT_DATA}/reference.csv ${KOPPLA_REPORT_DATA}/cosim.csv
  ERR_REGEX "warning: cosim.csv has no column 'p_C#out#Value': plotted from reference.csv only")

# The page opens on a window (the paper's Figure 8: 1 ms around the co-simulation's p_A peak).
koppla_report_page_test(window CMD ${KOPPLA_REPORT_DATA}/reference.csv ${KOPPLA_REPORT_DATA}/cosim.csv
  --window-at 0.030 --window 0.002
  ERR_REGEX "warning: cosim.csv has no column 'p_C#out#Value': plotted from reference.csv only")

# Declared units from the run summary beside the CSV: an FE history's (summary.json in its folder,
# one element selected from elout.csv) and a sensor's (sensor.json).
koppla_report_page_test(history CMD ${KOPPLA_REPORT_DATA}/elout.csv --select element=9 --signal von_mises)
koppla_report_page_test(declared CMD ${KOPPLA_REPORT_DATA}/sensor.csv --signal "p_A#out#Value")

# Bad input: one line naming the file and the culprit, exit code 2.
koppla_report_cli_test(bad.missing_signal 2 CMD report ${KOPPLA_REPORT_DATA}/reference.csv
  --signal "p_X#out#Value" -o bad.html
  ERR_REGEX "reference.csv: no column named 'p_X#out#Value'")
koppla_report_cli_test(bad.signal_missing_in_second 2 CMD report ${KOPPLA_REPORT_DATA}/reference.csv
  ${KOPPLA_REPORT_DATA}/cosim.csv --signal "Piston#P1#Velocity" -o bad.html
  ERR_REGEX "cosim.csv: no column named 'Piston#P1#Velocity'")
koppla_report_cli_test(bad.missing_file 2 CMD report ${KOPPLA_REPORT_DATA}/no_such.csv -o bad.html
  ERR_REGEX "no_such.csv: no such file")
koppla_report_cli_test(bad.window_outside 2 CMD report ${KOPPLA_REPORT_DATA}/reference.csv
  --window-at 5 -o bad.html ERR_REGEX "the window's centre 5 s is outside the runs")
koppla_report_cli_test(bad.window_width 2 CMD report ${KOPPLA_REPORT_DATA}/reference.csv
  --window-at 0.03 --window 0 -o bad.html ERR_REGEX "the window must be positive")
koppla_report_cli_test(bad.three_files 2 CMD report ${KOPPLA_REPORT_DATA}/reference.csv
  ${KOPPLA_REPORT_DATA}/cosim.csv ${KOPPLA_REPORT_DATA}/cosim.csv -o bad.html)
koppla_report_cli_test(bad.max_points 2 CMD report ${KOPPLA_REPORT_DATA}/reference.csv --max-points 3
  -o bad.html ERR_REGEX "--max-points: at least 4, got 3")
koppla_report_cli_test(bad.select_column 2 CMD report ${KOPPLA_REPORT_DATA}/elout.csv --select node=9
  --signal von_mises -o bad.html ERR_REGEX "elout.csv: --select: no column 'node'")
koppla_report_cli_test(bad.select_no_row 2 CMD report ${KOPPLA_REPORT_DATA}/elout.csv --select element=8
  --signal von_mises -o bad.html ERR_REGEX "elout.csv: --select: no row has element = 8")
koppla_report_cli_test(bad.not_a_csv 2 CMD report ${KOPPLA_REPORT_DATA}/README.md -o bad.html
  ERR_REGEX "README.md: no numeric data")
