include(GoogleTest)

# One folder per module, mirroring the sources.
# Helper: tamp_add_test(name [RUNS_TAMP] SOURCES... LIBS... [LABELS...]) builds one GoogleTest
# binary and registers its tests (RUNS_TAMP: it runs the `tamp` binary, named by TAMP_BINARY). Label `geometric` marks the slow tests that plan and simulate motions:
# `ctest -LE geometric` is the quick loop; -DTAMP_GEOMETRIC_TESTS=OFF leaves them out of the build
# (the sanitizer stage does).
function(tamp_add_test name)
  cmake_parse_arguments(T "RUNS_TAMP" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if("geometric" IN_LIST T_LABELS AND NOT TAMP_GEOMETRIC_TESTS)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main tamp_warnings)
  target_compile_definitions(${name} PRIVATE
    TAMP_DOMAINS_DIR="${TAMP_DOMAINS_DIR}"
    TAMP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(T_RUNS_TAMP)
    # Tests of the command line run the `tamp` binary of this build.
    target_compile_definitions(${name} PRIVATE TAMP_BINARY="$<TARGET_FILE:tamp>")
    add_dependencies(${name} tamp)
  endif()
  if(T_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

foreach(module support common idan pddl geometry domains apps analysis slurm)
  add_subdirectory(${module})
endforeach()
