#!/bin/bash
# One shard of an ntrailer sweep per array task: task I runs `ntrailer sweep SPEC --shard I/SHARDS`
# into OUT/shard-I. Submitted by tools/slurm/submit_sweep.sh, which sets the array and exports:
#   NTRAILER_BIN     the ntrailer executable
#   NTRAILER_SPEC    the sweep file
#   NTRAILER_OUT     the sweep's folder (shard-I/ and, after the merge, all/)
#   NTRAILER_SHARDS  the number of shards (not SLURM_ARRAY_TASK_COUNT: a resubmitted task is an
#                    array of its own)
# A task that is cut short (scancel, time limit, node failure) is simply submitted again: the sweep
# resumes, keeping its finished runs (docs/reliability.md). --jobs follows --cpus-per-task.
#SBATCH --job-name=ntrailer-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${NTRAILER_BIN:?}" "${NTRAILER_SPEC:?}" "${NTRAILER_OUT:?}" "${NTRAILER_SHARDS:?}"
i=${SLURM_ARRAY_TASK_ID:?not an array task}
status=0
"$NTRAILER_BIN" sweep "$NTRAILER_SPEC" --out "$NTRAILER_OUT/shard-$i" --shard "$i/$NTRAILER_SHARDS" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet || status=$?
# Exit 0: every run simulated; 3: every run has its row, but some were invalid input or crashed
# (their rows say why): the shard is complete, so the merge may go on. 1, 2, a signal: it is not.
[ "$status" -eq 3 ] && { echo "shard $i: some runs not simulated (see $NTRAILER_OUT/shard-$i/runs.csv)"; status=0; }
exit "$status"
