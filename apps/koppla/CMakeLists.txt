add_executable(koppla main.cpp Terminal.cpp SystemCommands.cpp)
target_sources(koppla PRIVATE AnalyzeCommands.cpp)
target_link_libraries(koppla PRIVATE koppla::hmf CLI11::CLI11 nlohmann_json::nlohmann_json koppla_warnings)
