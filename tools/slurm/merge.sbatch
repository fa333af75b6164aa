#!/bin/bash
# Merges the NTRAILER_SHARDS shard folders of a sweep into NTRAILER_OUT/all (runs.csv sorted by id,
# aggregate.md/.json recomputed). Submitted by tools/slurm/submit_sweep.sh with
# --dependency=afterok on the array, so it starts only when every shard has finished. Every shard
# folder is named: a missing shard fails the merge instead of leaving rows out.
#SBATCH --job-name=ntrailer-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${NTRAILER_BIN:?}" "${NTRAILER_OUT:?}" "${NTRAILER_SHARDS:?}"
shards=()
for ((i = 0; i < NTRAILER_SHARDS; i++)); do shards+=("$NTRAILER_OUT/shard-$i"); done
"$NTRAILER_BIN" merge "$NTRAILER_OUT/all" "${shards[@]}"
cat "$NTRAILER_OUT/all/aggregate.md"
