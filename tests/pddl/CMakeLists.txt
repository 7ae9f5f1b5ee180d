tamp_add_test(test_pddl
  SOURCES
    pddl_test_util.cpp
    parser_test.cpp
    adl_test.cpp
    grounder_test.cpp
    search_test.cpp
    cost_limits_test.cpp
    best_first_search_test.cpp
    landmark_test.cpp
    heuristic_test.cpp
    validator_test.cpp
    writer_test.cpp
    state_packer_test.cpp
    relevance_analysis_test.cpp
    solve_test.cpp
    pddl_tamp_loop_test.cpp
    time_limit_test.cpp
    reachable_states_test.cpp
  LIBS tamp::pddl tamp::pddl_writers tamp::domains)

# End-to-end tests of the `tamp plan` / `tamp pddl-write` subcommands (runs the binary).
if(TARGET tamp)
  tamp_add_test(test_pddl_cli RUNS_TAMP SOURCES cli_test.cpp
                LIBS tamp_test_support nlohmann_json::nlohmann_json)
endif()
