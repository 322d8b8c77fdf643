#!/bin/bash
# Joins the shards that campaign-shard.sbatch wrote (OUT/shard-0 .. OUT/shard-K-1) into OUT/merged, as the
# unsharded campaign would have written it (docs/cluster.md). Exit 2 with one line on a foreign shard, a gap (a task
# that did not finish: rerun it, it resumes) or an overlap.
#   sbatch --dependency=afterok:<array job id> scripts/slurm/campaign-merge.sbatch
#SBATCH --job-name=rcbf-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=rcbf-merge-%j.log
set -euo pipefail
RCBF=${RCBF:-build/rcbf}
OUT=${OUT:-results/cluster}
shopt -s nullglob
shards=("$OUT"/shard-*)
exec "$RCBF" campaign merge "${shards[@]}" --out "$OUT/merged"
