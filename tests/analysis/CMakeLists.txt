# analysis/ is Python: Debian's /usr/bin/python3 by name, because a pyenv python3 on PATH does not
# see Debian's matplotlib/numpy (BUILD.md). The tests use synthetic records they generate.
# One CTest entry per unittest class, so a failure names the concern. PicturesTest re-runs and
# renders runs with the tamp program (TAMP_BINARY).
foreach(suite FitTest ReportTest CensoredRunsTest CompactTableTest BadInputTest PicturesTest
       PaperLayoutsTest)
  add_test(NAME analysis.${suite}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_tamp_report.py -v ${suite})
  set_tests_properties(analysis.${suite} PROPERTIES
    TIMEOUT 300
    ENVIRONMENT "MPLBACKEND=Agg;TAMP_PAPER_TABLES=${CMAKE_SOURCE_DIR}/analysis/paper_tables.json;TAMP_BINARY=$<TARGET_FILE:tamp>")
endforeach()
