tamp_add_test(test_idan
  SOURCES
    test_and_or_graph.cpp
    test_graph_net_search.cpp
    test_graph_network.cpp
    test_graph_spec_loader.cpp
    test_legacy_import.cpp
    test_dot_export.cpp
    test_domain_graphs.cpp
    test_task_allocator.cpp
  LIBS tamp::idan tamp_test_support)
if(TAMP_DOT_EXECUTABLE)
  target_compile_definitions(test_idan PRIVATE TAMP_DOT_EXECUTABLE="${TAMP_DOT_EXECUTABLE}")
endif()
