tamp_add_bench(bench_pddl SOURCES bench_pddl.cpp LIBS tamp::pddl tamp::pddl_writers tamp::domains)
tamp_add_bench(bench_grounding SOURCES bench_grounding.cpp LIBS tamp::pddl)
