# Fixtures shared by tests and benchmarks (random AND/OR graphs, brute-force references).
add_library(tamp_test_support random_and_or_graph.cpp brute_force_and_or.cpp)
target_include_directories(tamp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tamp_test_support PUBLIC tamp::idan tamp::common PRIVATE tamp_warnings)
