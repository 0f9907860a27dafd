# The scripts users run: README's Slurm recipe on a single-node Slurm started for the test
# (a small grid in 4 shards). Exit 77 (Slurm cannot be installed or started here, e.g. not
# root) is reported as skipped, with the reason in the output.
add_test(NAME slurm_local
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm_local.sh --shards 4 --turn 0:2:1 --idle 0:5:2.5
          --fleet $<TARGET_FILE:fleet>)
set_tests_properties(slurm_local PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 COST 50
  PASS_REGULAR_EXPRESSION "merged results identical")
# scripts/options.sh, the scripts' shared option parsing and checks
add_test(NAME script_options COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/options_test.sh)
