#!/usr/bin/env bash
# Submits a sharded sweep to Slurm: an array of SHARDS tasks (tools/slurm/sweep_array.sbatch) and
# the merge (tools/slurm/merge.sbatch) as a job that waits for all of them (afterok).
#   tools/slurm/submit_sweep.sh SPEC OUT SHARDS [INDICES] [-- SBATCH_OPTION...]
# INDICES: the array tasks to submit (default 0-(SHARDS-1)); give one index, e.g. 3, to resubmit a
# shard that was cut short: it resumes, and a new merge waits for it. SBATCH_OPTIONs (e.g.
# --cpus-per-task=16 --time=04:00:00 --partition=long) go to both jobs. NTRAILER_BIN overrides the
# executable (default: build/bin/ntrailer of this checkout). Prints "ARRAY_JOBID MERGE_JOBID".
# Logs: OUT/logs/shard-I-JOBID.out, OUT/logs/merge-JOBID.out. Results: OUT/all/runs.csv.
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
spec=$(realpath "$1"); out=$(realpath -m "$2"); shards=$3; shift 3
indices="0-$((shards - 1))"
[ $# -gt 0 ] && [ "$1" != -- ] && { indices=$1; shift; }
[ "${1:-}" = -- ] && shift
bin=$(realpath "${NTRAILER_BIN:-$here/../../build/bin/ntrailer}")
mkdir -p "$out/logs"
export NTRAILER_BIN=$bin NTRAILER_SPEC=$spec NTRAILER_OUT=$out NTRAILER_SHARDS=$shards
array=$(sbatch --parsable --array="$indices" --output="$out/logs/shard-%a-%A.out" "$@" "$here/sweep_array.sbatch")
array=${array%%;*}  # --parsable prints JOBID or JOBID;CLUSTER
merge=$(sbatch --parsable --dependency="afterok:$array" --output="$out/logs/merge-%j.out" "$@" "$here/merge.sbatch")
echo "$array ${merge%%;*}"
