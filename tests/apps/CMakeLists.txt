tamp_add_test(test_apps_cli SOURCES cli_run_test.cpp LIBS tamp_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(test_apps_cli PRIVATE TAMP_BINARY="$<TARGET_FILE:tamp>")
add_dependencies(test_apps_cli tamp)
