add_subdirectory(integration)
add_subdirectory(report)
add_subdirectory(fuzz)
