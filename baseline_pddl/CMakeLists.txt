# tamp::pddl — the grounded PDDL baseline planner (parser, grounder, search, heuristics,
# validator) plus the C++ problem writers of the PDDL encodings of the four domains (they live
# here until the domains/ library exists).
add_library(tamp_pddl
  src/s_expression.cpp
  src/parser.cpp
  src/grounder.cpp
  src/ground_task.cpp
  src/state_registry.cpp
  src/mutex_groups.cpp
  src/state_packer.cpp
  src/successor_generator.cpp
  src/memory_usage.cpp
  src/plan_validator.cpp
  src/heuristics/simple_heuristics.cpp
  src/heuristics/relaxation_heuristic.cpp
  src/heuristics/lmcut_heuristic.cpp
  src/heuristics/heuristic_factory.cpp
  src/search/eager_search.cpp
  src/writers/clutter_scene.cpp
  src/writers/problem_writer.cpp
)
add_library(tamp::pddl ALIAS tamp_pddl)
target_include_directories(tamp_pddl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tamp_pddl PRIVATE tamp_warnings)
