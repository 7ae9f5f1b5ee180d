add_library(tamp_idan
  src/and_or_graph.cpp
  src/augmented_graph.cpp
  src/graph_net_search.cpp
  src/graph_network.cpp
  src/task_planner.cpp
)
add_library(tamp::idan ALIAS tamp_idan)
target_include_directories(tamp_idan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tamp_idan PRIVATE tamp_warnings)
