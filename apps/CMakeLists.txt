# The `tamp` command line. CLI11 is parsed only in tamp_main.cpp (it costs ~10 s per TU);
# each subcommand's work lives in its own file behind a plain options struct.
# tamp_render: pictures and the replay page of run traces (`tamp render`, bench/). The page's
# HTML lives in render/replay_page.html and is compiled in as a string.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/render/replay_page.html TAMP_REPLAY_PAGE_HTML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS render/replay_page.html)
configure_file(render/replay_page_template.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cpp @ONLY)
add_library(tamp_render
  render/replay_frames.cpp
  render/replay_page.cpp
  render/top_down_svg.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cpp
)
target_include_directories(tamp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tamp_render PUBLIC tamp::domains PRIVATE tamp::common nlohmann_json::nlohmann_json tamp_warnings)

add_executable(tamp
  tamp_main.cpp
  render_command.cpp
  error_line.cpp
  graph_commands.cpp
  kitchen_command.cpp
  multi_clutter_command.cpp
  option_values.cpp
  output_file.cpp
  plan_command.cpp
  run_commands.cpp
)
target_link_libraries(tamp PRIVATE tamp_render tamp::common tamp::idan tamp::pddl tamp::pddl_writers tamp::domains CLI11::CLI11 nlohmann_json::nlohmann_json tamp_warnings)
target_compile_definitions(tamp PRIVATE TAMP_VERSION="${PROJECT_VERSION}")

# `cmake --install build --prefix P` gives P/bin/tamp and its data in P/share/tamp/domains,
# where the binary looks for it (common/include/tamp/common/data_dir.h): the graph specs, PDDL
# domains and robot models, not the domains' C++ sources.
install(TARGETS tamp RUNTIME DESTINATION bin)
install(DIRECTORY ${TAMP_DOMAINS_DIR}/ DESTINATION share/tamp/domains
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.pddl" PATTERN "*.urdf" PATTERN "*.graph"
        PATTERN "src" EXCLUDE PATTERN "include" EXCLUDE PATTERN "pddl_writers" EXCLUDE)
