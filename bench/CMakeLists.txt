# Google Benchmark suites, one binary per module. Run e.g. build/bench/bench_idan.
function(tamp_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark tamp_warnings)
  target_compile_definitions(${name} PRIVATE TAMP_DOMAINS_DIR="${TAMP_DOMAINS_DIR}")
endfunction()

foreach(module idan pddl geometry domains render)
  add_subdirectory(${module})
endforeach()
