# tamp::pddl — the grounded PDDL baseline planner (parser, grounder, search, heuristics,
# validator). Domain-independent: the problem writers of the domains' encodings live in
# domains/pddl_writers (tamp::pddl_writers).
add_library(tamp_pddl
  src/s_expression.cpp
  src/parser.cpp
  src/adl_normaliser.cpp
  src/grounder.cpp
  src/ground_task.cpp
  src/relevance_analysis.cpp
  src/cost.cpp
  src/state_registry.cpp
  src/mutex_groups.cpp
  src/state_packer.cpp
  src/successor_generator.cpp
  src/plan_validator.cpp
  src/reachable_states.cpp
  src/heuristics/simple_heuristics.cpp
  src/heuristics/relaxation_heuristic.cpp
  src/heuristics/lmcut_heuristic.cpp
  src/heuristics/landmark_graph.cpp
  src/heuristics/landmark_count_heuristic.cpp
  src/heuristics/heuristic_factory.cpp
  src/search/eager_search.cpp
  src/search/best_first_search.cpp
  src/search/planner_configuration.cpp
  src/search/search_factory.cpp
  src/solve.cpp
  src/pddl_tamp_loop.cpp
)
add_library(tamp::pddl ALIAS tamp_pddl)
target_include_directories(tamp_pddl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tamp_pddl PUBLIC tamp::common PRIVATE tamp_warnings)
