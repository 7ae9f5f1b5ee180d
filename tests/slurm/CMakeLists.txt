# scripts/slurm_merge.py on shard folders the test writes (no Slurm needed; in the default run).
add_test(NAME slurm.MergeTest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_merge.py -v MergeTest)
set_tests_properties(slurm.MergeTest PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "TAMP_BINARY=$<TARGET_FILE:tamp>")

# scripts/slurm_sweep.sh on a one-node Slurm started on this machine. It installs slurm-wlm and
# munge when missing and starts daemons, so it runs only with TAMP_SLURM_TEST=1 in the
# environment (and as root); otherwise it reports itself skipped:
#   TAMP_SLURM_TEST=1 ctest --test-dir build -L slurm --output-on-failure
add_test(NAME slurm.local_cluster
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_local_slurm.sh $<TARGET_FILE:tamp>)
set_tests_properties(slurm.local_cluster PROPERTIES
  LABELS slurm
  SKIP_RETURN_CODE 77
  TIMEOUT 900
  RUN_SERIAL TRUE)
