include(GoogleTest)

# One folder per module, mirroring the sources.
# Helper: tamp_add_test(name [RUNS_TAMP] SOURCES... LIBS... [LABELS...]) builds one GoogleTest
# binary and registers its tests (RUNS_TAMP: it runs the `tamp` binary, named by TAMP_BINARY). Label `geometric` marks the slow tests that plan and simulate motions:
# `ctest -LE geometric` is the quick loop; -DTAMP_GEOMETRIC_TESTS=OFF leaves them out of the build
# (the sanitizer stage does).
set(TAMP_TEST_TMPDIR "${CMAKE_BINARY_DIR}/test_tmp")
file(MAKE_DIRECTORY "${TAMP_TEST_TMPDIR}")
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
  # ::testing::TempDir() in this build's own folder, not /tmp: tests that write a fixed file name
  # there would otherwise race with the same test of another build's suite on the machine.
  set(test_env ENVIRONMENT "TEST_TMPDIR=${TAMP_TEST_TMPDIR}")
  if(T_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}" ${test_env})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${test_env})
  endif()
endfunction()

foreach(module support common idan pddl geometry domains apps analysis slurm)
  add_subdirectory(${module})
endforeach()
