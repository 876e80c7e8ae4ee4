# FMUs of system models: the model's FMU interface, the exporter (koppla_fmi_export) and the
# generic runtime library every exported FMU carries (koppla_fmu_runtime.so).

# The FMU binary, built once for all models: it loads resources/model.hmf at fmi2Instantiate.
# core/tlm/hmf are linked in statically (position-independent); hidden visibility and the version
# script leave exactly the 34 fmi2* functions exported. It compiles the two small koppla::fmi
# sources it needs (file URIs, the VariableType names) instead of linking koppla::fmi, which would
# bring libzip and libdl into every FMU.
add_library(koppla_fmu_runtime MODULE
  runtime/Fmi2Functions.cpp runtime/RuntimeInstance.cpp runtime/SystemModelFactory.cpp ModelInterface.cpp
  ${PROJECT_SOURCE_DIR}/src/fmi/FileUri.cpp ${PROJECT_SOURCE_DIR}/src/fmi/ModelDescription.cpp)
set_target_properties(koppla_fmu_runtime PROPERTIES
  PREFIX "" OUTPUT_NAME koppla_fmu_runtime
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/exports.map)
target_link_libraries(koppla_fmu_runtime PRIVATE koppla::hmf koppla_warnings)
target_link_options(koppla_fmu_runtime PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/runtime/exports.map
  $<$<NOT:$<BOOL:${KOPPLA_FUZZ}>>:-Wl,--no-undefined> # clang leaves the sanitizer runtime to the program
  $<$<NOT:$<CONFIG:Debug>>:-s>) # every FMU carries it: no debug information outside Debug builds

koppla_add_library(fmi_export
  SOURCES ModelInterface.cpp FmuExport.cpp
  DEPENDS koppla::hmf koppla::fmi
  PRIVATE_DEPENDS pugixml::pugixml)
target_compile_definitions(koppla_fmi_export PRIVATE
  KOPPLA_FMU_RUNTIME_BUILD_PATH="$<TARGET_FILE:koppla_fmu_runtime>")
add_dependencies(koppla_fmi_export koppla_fmu_runtime)

if(KOPPLA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
