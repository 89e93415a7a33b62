#!/usr/bin/env bash
# A sweep across the machines of a Slurm cluster: one array task per shard,
# then one merge. Submit from the repository root (after building ifd):
#
#   sbatch tools/sweep_slurm.sh data/sweeps/straight_roll_period_speed.yaml out/sweep
#
# Each task runs the slice K of N (--shard=$SLURM_ARRAY_TASK_ID/N) into
# OUT/shard_K with all its cores (--jobs=$SLURM_CPUS_PER_TASK); a task that
# is stopped (time limit, pre-emption) and run again continues where it
# stopped (--resume). When all tasks are done, merge:
#
#   build/bin/ifd --merge='out/sweep/shard_*' --output_dir=out/sweep/all
#
# (or submit the merge with --dependency=afterok:<array job id>). The merge
# refuses a missing or incomplete shard by name. N must match --array.
#SBATCH --job-name=ifd-sweep
#SBATCH --array=0-3
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=ifd-sweep-%A_%a.log
set -euo pipefail

sweep=${1:?usage: sbatch tools/sweep_slurm.sh SWEEP.yaml OUT_DIR}
out=${2:?usage: sbatch tools/sweep_slurm.sh SWEEP.yaml OUT_DIR}
shards=${SLURM_ARRAY_TASK_COUNT:-4}
k=${SLURM_ARRAY_TASK_ID:?run with sbatch (an array task)}
ifd=${IFD:-build/bin/ifd}

resume=()
[ -f "$out/shard_$k/sweep.json" ] && resume=(--resume)
exec "$ifd" --sweep="$sweep" --shard="$k/$shards" \
  --jobs="${SLURM_CPUS_PER_TASK:-0}" --validate=false \
  --output_dir="$out/shard_$k" "${resume[@]}"
