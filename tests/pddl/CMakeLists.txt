tamp_add_test(test_pddl
  SOURCES
    pddl_test_util.cpp
    parser_test.cpp
    grounder_test.cpp
    search_test.cpp
    heuristic_test.cpp
    validator_test.cpp
    writer_test.cpp
    state_packer_test.cpp
  LIBS tamp::pddl)
