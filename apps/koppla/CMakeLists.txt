add_executable(koppla main.cpp Terminal.cpp SystemCommands.cpp ReportCommand.cpp)
target_sources(koppla PRIVATE AnalyzeCommands.cpp)
target_link_libraries(koppla PRIVATE koppla::hmf koppla::report CLI11::CLI11 nlohmann_json::nlohmann_json koppla_warnings)
