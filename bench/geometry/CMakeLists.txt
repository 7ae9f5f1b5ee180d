tamp_add_bench(bench_geometry SOURCES bench_geometry.cpp LIBS tamp::geometry)
# Reuses the planning test fixture (scenes, seeded states).
target_include_directories(bench_geometry PRIVATE ${CMAKE_SOURCE_DIR}/tests/geometry)
