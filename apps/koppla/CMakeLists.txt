add_executable(koppla main.cpp Terminal.cpp SystemCommands.cpp ReportCommand.cpp ComponentRegistry.cpp)
target_sources(koppla PRIVATE AnalyzeCommands.cpp FmuCommands.cpp FmuExportCommand.cpp FeCommands.cpp CosimCommands.cpp)
target_link_libraries(koppla PRIVATE koppla::hmf koppla::report koppla::fmi koppla::fmi_components
  koppla::fmi_export koppla::fe_output koppla::fe_run koppla::dyna koppla::gmsh koppla::cosim pugixml::pugixml CLI11::CLI11
  nlohmann_json::nlohmann_json koppla_warnings)
