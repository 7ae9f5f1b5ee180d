add_library(tamp_idan
  src/and_or_graph.cpp
  src/augmented_graph.cpp
  src/dot_export.cpp
  src/graph_net_search.cpp
  src/graph_network.cpp
  src/replaying_reset.cpp
  src/legacy_graph_import.cpp
  src/task_allocator.cpp
  src/task_decomposition.cpp
  src/task_planner.cpp
  src/tmp_idan_loop.cpp
  src/yaml_graph_spec.cpp
)
add_library(tamp::idan ALIAS tamp_idan)
target_include_directories(tamp_idan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tamp_idan PUBLIC tamp::common PRIVATE yaml-cpp tamp_warnings)
