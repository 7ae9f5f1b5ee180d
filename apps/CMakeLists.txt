# The `tamp` command line. CLI11 is parsed only in tamp_main.cpp (it costs ~10 s per TU);
# each subcommand's work lives in its own file behind a plain options struct.
add_executable(tamp
  tamp_main.cpp
  graph_commands.cpp
  plan_command.cpp
  run_commands.cpp
)
target_link_libraries(tamp PRIVATE tamp::common tamp::idan tamp::pddl tamp::pddl_writers tamp::domains CLI11::CLI11 nlohmann_json::nlohmann_json tamp_warnings)
target_compile_definitions(tamp PRIVATE TAMP_DOMAINS_DIR="${TAMP_DOMAINS_DIR}")
