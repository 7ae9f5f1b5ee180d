include(GoogleTest)

# One folder per module, mirroring the sources; each joins once it has a CMakeLists.txt.
# Helper: tamp_add_test(name SOURCES... LIBS...) builds one GoogleTest binary and registers its tests.
function(tamp_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main tamp_warnings)
  target_compile_definitions(${name} PRIVATE
    TAMP_DOMAINS_DIR="${TAMP_DOMAINS_DIR}"
    TAMP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module support common idan pddl geometry domains apps analysis)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
