#!/bin/bash
# One shard of an `rcbf campaign` per task of a Slurm job array (docs/cluster.md). Task I of K runs the runs
# i with i mod K = I into OUT/shard-I; campaign-merge.sbatch joins the K folders when every task has finished.
#   jid=$(sbatch --parsable --array=0-2 scripts/slurm/campaign-shard.sbatch)        # K = 3: tasks 0..K-1
#   sbatch --dependency=afterok:$jid scripts/slurm/campaign-merge.sbatch
# Without Slurm (one node): SLURM_ARRAY_TASK_ID=I SLURM_ARRAY_TASK_COUNT=K bash scripts/slurm/campaign-shard.sbatch
#SBATCH --job-name=rcbf-shard
#SBATCH --array=0-2
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=rcbf-shard-%A_%a.log
set -euo pipefail
RCBF=${RCBF:-build/rcbf}      # the same build on every node: merge refuses shards of another version or QP kernel
RUNS=${RUNS:-100}
SEED=${SEED:-1}
OUT=${OUT:-results/cluster}
CONTROLLERS=${CONTROLLERS:-nominal,robust}
I=${SLURM_ARRAY_TASK_ID:?set by sbatch --array (or by hand: the shard index, 0-based)}
K=${SLURM_ARRAY_TASK_COUNT:?set by sbatch --array (or by hand: the number of shards)}
# --resume: a requeued (preempted) task keeps every run it finished and completes the rest.
exec "$RCBF" campaign --runs "$RUNS" --seed "$SEED" --controllers "$CONTROLLERS" --jobs "${SLURM_CPUS_PER_TASK:-2}" \
  --shard "$I/$K" --out "$OUT/shard-$I" --resume --no-plots --no-progress
