# The binary finds its data where it is installed, and where TAMP_DATA_DIR says, not only in the
# source tree it was built from: `cmake --install` into a scratch prefix, then commands that read
# domain files (a graph spec, a PDDL domain, the robot URDFs) print or fail on the path they used.
# Run with -DBUILD_DIR=... -DWORK_DIR=... (tests/apps/CMakeLists.txt).
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
# A copied tree moves too: the binary looks beside itself, not at the install prefix.
file(COPY "${WORK_DIR}/prefix/" DESTINATION "${WORK_DIR}/moved")
set(tamp "${WORK_DIR}/moved/bin/tamp")
set(share "${WORK_DIR}/moved/share/tamp/domains")

function(run_tamp expected_rc)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "${ARGN}: exit ${rc}, expected ${expected_rc}\n${out}\n${err}")
  endif()
  set(out "${out}${err}" PARENT_SCOPE)
endfunction()

# The demo names the spec it loaded: the installed one.
run_tamp(0 "${tamp}" demo --no-svg --out "${WORK_DIR}/demo.dot")
string(FIND "${out}" "from ${share}/clutter/clutter.graph.yaml" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the demo did not load the installed spec:\n${out}")
endif()
# pddl-write copies the installed PDDL domain.
run_tamp(0 "${tamp}" pddl-write clutter -o "${WORK_DIR}/pddl")
file(READ "${share}/clutter/pddl/clutter-conditional.pddl" installed)
file(READ "${WORK_DIR}/pddl/clutter-conditional-domain.pddl" written)
if(NOT installed STREQUAL written)
  message(FATAL_ERROR "pddl-write did not copy the installed domain")
endif()
# TAMP_DATA_DIR wins over both; without robots/ there a geometric run names the URDF it wanted.
file(COPY "${share}/" DESTINATION "${WORK_DIR}/override")
file(REMOVE_RECURSE "${WORK_DIR}/override/robots")
run_tamp(0 ${CMAKE_COMMAND} -E env "TAMP_DATA_DIR=${WORK_DIR}/override" "${tamp}" demo --no-svg
         --out "${WORK_DIR}/demo2.dot")
string(FIND "${out}" "from ${WORK_DIR}/override/clutter/clutter.graph.yaml" at)
if(at EQUAL -1)
  message(FATAL_ERROR "TAMP_DATA_DIR was not used:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env "TAMP_DATA_DIR=${WORK_DIR}/override" "${tamp}" run
                        --world geometric --objects 4 --seed 4
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "${WORK_DIR}/override/robots" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "a geometric run did not look for its robot in TAMP_DATA_DIR (exit ${rc}):\n${err}")
endif()
# With the installed robots the same geometric run reads the installed URDF and solves.
run_tamp(0 "${tamp}" run --world geometric --objects 4 --seed 4)
file(REMOVE_RECURSE "${WORK_DIR}")
