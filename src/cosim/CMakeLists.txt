# The co-simulation (docs/theory/cosim.md):
#   koppla_cosim_config  the keyword configuration and the FMU's variables (generator, FMU, FE side)
#   koppla_cosim         the FE side (StructureCoupling, serve) and the FMU generator
#   koppla_cosim_fmu.so  the generated FMU's binary: a TCP client of the FE side
koppla_add_library(cosim_config
  SOURCES config/CosimConfig.cpp config/CosimInterface.cpp
  DEPENDS koppla::core koppla::dyna koppla::link)

koppla_add_library(cosim
  SOURCES StructureCoupling.cpp Serve.cpp FmuGenerator.cpp
  DEPENDS koppla::cosim_config koppla::link koppla::fe_run koppla::fmi koppla::fmi_export
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

# The FMU binary, built once for all configurations: it reads resources/cosim.k at
# fmi2Instantiate. The generic fmi2* adapter of src/fmi/export/runtime, the client's model and the
# configuration reader linked in statically; exactly the 34 fmi2* functions exported.
set(KOPPLA_FMU_RUNTIME_DIR ${PROJECT_SOURCE_DIR}/src/fmi/export/runtime)
add_library(koppla_cosim_fmu MODULE
  ${KOPPLA_FMU_RUNTIME_DIR}/Fmi2Functions.cpp fmu/CosimRuntime.cpp
  ${PROJECT_SOURCE_DIR}/src/fmi/FileUri.cpp)
set_target_properties(koppla_cosim_fmu PROPERTIES
  PREFIX "" OUTPUT_NAME koppla_cosim_fmu
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON
  LINK_DEPENDS ${KOPPLA_FMU_RUNTIME_DIR}/exports.map)
target_link_libraries(koppla_cosim_fmu PRIVATE koppla::cosim_config koppla::link koppla_warnings)
target_link_options(koppla_cosim_fmu PRIVATE
  -Wl,--version-script=${KOPPLA_FMU_RUNTIME_DIR}/exports.map
  $<$<NOT:$<BOOL:${KOPPLA_FUZZ}>>:-Wl,--no-undefined> # clang leaves the sanitizer runtime to the program
  $<$<NOT:$<CONFIG:Debug>>:-s>)
target_compile_definitions(koppla_cosim PRIVATE
  KOPPLA_COSIM_FMU_BUILD_PATH="$<TARGET_FILE:koppla_cosim_fmu>")
add_dependencies(koppla_cosim koppla_cosim_fmu)

if(KOPPLA_BUILD_TESTS)
  file(GLOB KOPPLA_COSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  koppla_add_test(koppla_cosim_tests
    SOURCES ${KOPPLA_COSIM_TEST_SOURCES}
    DEPENDS koppla::cosim koppla::fmi_components koppla_test_support nlohmann_json::nlohmann_json)
  # The fault tests start the FE side as a process of its own, to kill it.
  target_compile_definitions(koppla_cosim_tests PRIVATE KOPPLA_BINARY="$<TARGET_FILE:koppla>")
  add_dependencies(koppla_cosim_tests koppla koppla_cosim_fmu)
endif()

if(KOPPLA_BUILD_TESTS)
  # The generated FMU driven by the independent C importer against a live `koppla cosim serve`.
  add_test(NAME cosim.independent_importer
    COMMAND ${CMAKE_COMMAND} -DKOPPLA=$<TARGET_FILE:koppla>
      -DIMPORTER=$<TARGET_FILE:koppla_independent_importer>
      -DDATA=${PROJECT_SOURCE_DIR}/tests/data/cosim
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/independent importer"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/RunCosimImporter.cmake)
endif()
