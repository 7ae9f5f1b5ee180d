tamp_add_test(test_domains
  SOURCES
    test_clutter_instance.cpp
    test_clutter_idan.cpp
    test_clutter_motion_failure.cpp
    test_clutter_pddl.cpp
    test_clutter_knowledge_base.cpp
    test_symbolic_motion_planner.cpp
    test_clutter_loops_agree.cpp
    test_nothing_lost.cpp
    nothing_lost.cpp
    test_pddl_problem.cpp
  LIBS tamp::domains tamp::pddl_writers)
tamp_add_test(test_domains_geometric
  SOURCES
    test_geometric_clutter.cpp
    test_geometric_clutter_push.cpp
    test_geometric_clutter_retries.cpp
    test_geometric_clutter_workflow.cpp
    test_nothing_lost_geometric.cpp
    nothing_lost.cpp
  LIBS tamp::domains tamp::geometry
  LABELS geometric)
tamp_add_test(test_multi_clutter
  SOURCES
    test_multi_clutter_execution_learning.cpp
    test_multi_clutter_knowledge_base.cpp
    test_multi_clutter_obstacles.cpp
    test_multi_clutter_runs.cpp
  LIBS tamp::domains nlohmann_json::nlohmann_json)

tamp_add_test(test_hanoi
  SOURCES
    test_hanoi_detour.cpp
    test_hanoi_geometry.cpp
    test_hanoi_learning.cpp
    test_hanoi_put_back.cpp
    test_hanoi_runs.cpp
  LIBS tamp::domains tamp::pddl_writers)

tamp_add_test(test_hanoi_geometric SOURCES test_hanoi_geometric.cpp test_hanoi_offered_motions.cpp test_hanoi_prediction_geometric.cpp
              LIBS tamp::domains tamp::geometry LABELS geometric)

tamp_add_test(test_run_trace SOURCES test_run_trace.cpp LIBS tamp::domains)
tamp_add_test(test_run_trace_geometric SOURCES test_run_trace_geometric.cpp
              LIBS tamp::domains tamp::geometry LABELS geometric)

tamp_add_test(test_kitchen SOURCES test_kitchen.cpp LIBS tamp::domains)
tamp_add_test(test_kitchen_folded SOURCES test_kitchen_folded.cpp LIBS tamp::domains)
tamp_add_test(test_multi_clutter_geometric
  SOURCES test_multi_clutter_geometric.cpp
  LIBS tamp::domains tamp::geometry
  LABELS geometric)

tamp_add_test(test_kitchen_geometric SOURCES test_kitchen_geometric.cpp
              LIBS tamp::domains tamp::geometry LABELS geometric)
