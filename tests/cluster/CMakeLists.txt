# Sweeps on a real Slurm (label: cluster): a private one-node cluster started by the test itself.
# Skipped (exit 77) unless root with slurm-wlm and munge installed; .ci/run sets
# NTRAILER_REQUIRE_CLUSTER=1, which turns that skip into a failure.
add_test(NAME cluster.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR})
# COST (its Release seconds on a quiet 2-core machine): ctest -j starts the costliest tests first, so on a
# clean clone (no timings recorded yet) this one no longer starts last and runs alone at the end.
set_tests_properties(cluster.slurm PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 600 COST 25)
