tamp_add_bench(bench_idan SOURCES bench_idan.cpp LIBS tamp::idan tamp_test_support)
