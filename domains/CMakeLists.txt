# tamp_domains: the paper's domains (scene/instance generators, knowledge bases, TMP interfaces)
# and the run records both planners write. Graph specs and PDDL files live beside the code in
# domains/<domain>/.
# The commit in run records, refreshed at every build (not only at configure time).
set(TAMP_CODE_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/code_version.cpp)
add_custom_target(tamp_code_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${TAMP_CODE_VERSION_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/WriteCodeVersion.cmake
  BYPRODUCTS ${TAMP_CODE_VERSION_CPP}
  COMMENT "code version for run records")

# tamp::pddl_writers — problem writers of the domains' PDDL encodings (domains/<d>/pddl/), free of
# geometry. Problems by size and seed (tamp/domains/pddl_problem.h) are in tamp_domains, because
# clutter instances come from the clutter domain's one generator and knowledge base.
add_library(tamp_pddl_writers
  pddl_writers/src/clutter_scene.cpp
  pddl_writers/src/problem_writer.cpp
)
add_library(tamp::pddl_writers ALIAS tamp_pddl_writers)
target_include_directories(tamp_pddl_writers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pddl_writers/include)
target_link_libraries(tamp_pddl_writers PUBLIC tamp::pddl PRIVATE tamp_warnings)

add_library(tamp_domains
  src/run_record.cpp
  src/loop_records.cpp
  src/run_status.cpp
  src/world_kind.cpp
  src/pddl_problem.cpp
  src/pddl_planner_config.cpp
  ${TAMP_CODE_VERSION_CPP}
  clutter/src/clutter_instance.cpp
  clutter/src/clutter_state.cpp
  clutter/src/clutter_failures.cpp
  clutter/src/symbolic_clutter_world.cpp
  clutter/src/clutter_knowledge_base.cpp
  clutter/src/target_blocking_set.cpp
  clutter/src/symbolic_motion_planner.cpp
  clutter/src/clutter_idan_interface.cpp
  clutter/src/target_grasp_query.cpp
  clutter/src/clutter_problem.cpp
  clutter/src/clutter_backend.cpp
  clutter/src/clutter_problem_writer.cpp
  clutter/src/clutter_action_binding.cpp
  clutter/src/clutter_runs.cpp
  clutter/src/clutter_pddl_run.cpp
  clutter/src/geometric_clutter_instance.cpp
  clutter/src/geometric_clutter_motion_planner.cpp
  clutter/src/geometric_clutter_world.cpp
  multi_clutter/src/multi_clutter_scene.cpp
  multi_clutter/src/obstacle_identification.cpp
  multi_clutter/src/multi_clutter_instance.cpp
  multi_clutter/src/multi_clutter_state.cpp
  multi_clutter/src/symbolic_multi_clutter_world.cpp
  multi_clutter/src/multi_clutter_knowledge_base.cpp
  multi_clutter/src/multi_clutter_idan_interface.cpp
  multi_clutter/src/multi_clutter_problem_writer.cpp
  multi_clutter/src/multi_clutter_action_binding.cpp
  multi_clutter/src/multi_clutter_runs.cpp
  multi_clutter/src/geometric_multi_clutter_scene.cpp
  multi_clutter/src/geometric_grasp_angles.cpp
  multi_clutter/src/geometric_multi_clutter_world.cpp
  multi_clutter/src/geometric_multi_clutter_motion_planner.cpp
  hanoi/src/hanoi_state.cpp
  hanoi/src/hanoi_scene.cpp
  hanoi/src/hanoi_geometry.cpp
  hanoi/src/hanoi_grasps.cpp
  hanoi/src/geometric_hanoi_world.cpp
  hanoi/src/geometric_hanoi_motion_planner.cpp
  hanoi/src/hanoi_move_policy.cpp
  hanoi/src/symbolic_hanoi_world.cpp
  hanoi/src/hanoi_knowledge_base.cpp
  hanoi/src/hanoi_idan_interface.cpp
  hanoi/src/hanoi_problem_writer.cpp
  hanoi/src/hanoi_runs.cpp
  hanoi/src/hanoi_failures.cpp
  kitchen/src/kitchen_state.cpp
  kitchen/src/kitchen_layout.cpp
  kitchen/src/symbolic_kitchen_world.cpp
  kitchen/src/kitchen_knowledge_base.cpp
  kitchen/src/kitchen_idan_interface.cpp
  kitchen/src/kitchen_problem_writer.cpp
  kitchen/src/kitchen_runs.cpp
  kitchen/src/kitchen_trace.cpp
  kitchen/src/geometric_kitchen_scene.cpp
  kitchen/src/geometric_kitchen_world.cpp
  clutter/src/clutter_trace.cpp
  multi_clutter/src/multi_clutter_trace.cpp
  hanoi/src/hanoi_trace.cpp
  src/run_trace.cpp
  src/run_trace_recorder.cpp
  src/geometry_trace.cpp
)
add_library(tamp::domains ALIAS tamp_domains)
add_dependencies(tamp_domains tamp_code_version)
target_include_directories(tamp_domains PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/clutter/include
  ${CMAKE_CURRENT_SOURCE_DIR}/multi_clutter/include
  ${CMAKE_CURRENT_SOURCE_DIR}/hanoi/include
  ${CMAKE_CURRENT_SOURCE_DIR}/kitchen/include)
target_link_libraries(tamp_domains PUBLIC tamp::idan tamp::geometry tamp::pddl tamp::common PRIVATE tamp::pddl_writers nlohmann_json::nlohmann_json tamp_warnings)
target_compile_definitions(tamp_domains PRIVATE
  TAMP_DOMAINS_DIR="${TAMP_DOMAINS_DIR}")
