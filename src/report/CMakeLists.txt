# koppla report: one self-contained HTML page of interactive plots. The page's template, script and
# style are real files in web/; uPlot comes from npm (web/package-lock.json, put into
# web/node_modules by tools/install-deps). EmbedAssets.cmake compiles them in as string literals
# at build time: nothing is fetched while building, and a report needs nothing at run time.
set(KOPPLA_WEB_DIR ${PROJECT_SOURCE_DIR}/web)
set(KOPPLA_UPLOT_DIR ${KOPPLA_WEB_DIR}/node_modules/uplot)
if(NOT EXISTS ${KOPPLA_UPLOT_DIR}/dist/uPlot.iife.min.js)
  message(FATAL_ERROR "koppla report needs uPlot from npm, and ${KOPPLA_UPLOT_DIR} is missing: "
                      "run tools/install-deps (it runs npm ci in web/)")
endif()

set(koppla_report_assets
  pageTemplate=${KOPPLA_WEB_DIR}/report.html.in
  pageScript=${KOPPLA_WEB_DIR}/report.js
  pageStyle=${KOPPLA_WEB_DIR}/report.css
  uplotScript=${KOPPLA_UPLOT_DIR}/dist/uPlot.iife.min.js
  uplotStyle=${KOPPLA_UPLOT_DIR}/dist/uPlot.min.css
  uplotLicense=${KOPPLA_UPLOT_DIR}/LICENSE)
set(koppla_report_inputs ${KOPPLA_UPLOT_DIR}/package.json)
foreach(asset IN LISTS koppla_report_assets)
  string(REGEX REPLACE "^[^=]*=" "" path "${asset}")
  list(APPEND koppla_report_inputs ${path})
endforeach()
string(REPLACE ";" "|" koppla_report_asset_arg "${koppla_report_assets}")
set(koppla_report_generated ${CMAKE_CURRENT_BINARY_DIR}/ReportAssets.cpp)
add_custom_command(
  OUTPUT ${koppla_report_generated}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${koppla_report_generated}" "-DASSETS=${koppla_report_asset_arg}"
          "-DUPLOT_PACKAGE=${KOPPLA_UPLOT_DIR}/package.json" -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedAssets.cmake
  DEPENDS ${koppla_report_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedAssets.cmake
  COMMENT "Embedding web/ and uPlot into the koppla report page"
  VERBATIM)

koppla_add_library(report
  SOURCES Report.cpp ${koppla_report_generated}
  DEPENDS koppla::core
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

if(KOPPLA_BUILD_TESTS)
  file(GLOB KOPPLA_REPORT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  koppla_add_test(koppla_report_tests
    SOURCES ${KOPPLA_REPORT_TEST_SOURCES}
    DEPENDS koppla::report nlohmann_json::nlohmann_json)
endif()
