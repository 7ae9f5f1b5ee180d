tamp_add_test(test_apps_cli RUNS_TAMP
              SOURCES cli_run_test.cpp cli_bad_input_test.cpp cli_write_errors_test.cpp
                      cli_sweep_test.cpp cli_determinism_test.cpp cli_multi_clutter_test.cpp
                      cli_hanoi_test.cpp cli_kitchen_test.cpp
              LIBS tamp_test_support nlohmann_json::nlohmann_json)
tamp_add_test(test_apps_cli_geometric RUNS_TAMP
              SOURCES cli_determinism_geometric_test.cpp cli_limits_geometric_test.cpp
              LIBS tamp_test_support nlohmann_json::nlohmann_json LABELS geometric)

# The option parser and the error line, compiled from apps/ (the `tamp` binary is no library).
tamp_add_test(test_apps_options
              SOURCES option_values_test.cpp ${CMAKE_SOURCE_DIR}/apps/option_values.cpp
                      ${CMAKE_SOURCE_DIR}/apps/error_line.cpp)
target_include_directories(test_apps_options PRIVATE ${CMAKE_SOURCE_DIR}/apps)

# An installed or copied binary reads its data from share/tamp/domains or TAMP_DATA_DIR.
if(TAMP_GEOMETRIC_TESTS)
  add_test(NAME apps.RelocatedInstall
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/relocated_install
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/relocated_install_test.cmake)
  set_tests_properties(apps.RelocatedInstall PROPERTIES LABELS geometric TIMEOUT 300)
endif()

# The replay page in headless chromium (test_replay_page_browser.py: standard library only, run by
# Debian's /usr/bin/python3 as analysis/ is); skipped (77) with a message where chromium is not
# installed. Labelled geometric: its traces come from geometric runs (4 objects; 64, first graph).
if(TAMP_GEOMETRIC_TESTS)
  add_test(NAME apps.ReplayPageBrowser
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_page_browser.py
                   $<TARGET_FILE:tamp> ${CMAKE_CURRENT_BINARY_DIR}/replay_browser)
  set_tests_properties(apps.ReplayPageBrowser PROPERTIES
                       SKIP_RETURN_CODE 77 LABELS "geometric;browser" TIMEOUT 900)
endif()

tamp_add_test(test_render SOURCES render_test.cpp LIBS tamp_render tamp::domains)
tamp_add_test(test_render_cli RUNS_TAMP SOURCES render_cli_test.cpp LIBS tamp_test_support)
