#!/bin/bash
# A Slurm job array that renders one vkshade capture in shards (README "Scale-out").
#
#   sbatch --array=0-3 render_shards.sbatch OUT_DIR --frames 240 [scene flags...]
#   vkshade merge --out OUT_DIR/all OUT_DIR/shard-*        # after the array has finished
#
# Array task I renders block I of the frames into OUT_DIR/shard-I: vkshade reads I and N from
# SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT (--shard auto/auto), so
# the array's size is the shard count. --resume makes a failed task safe to rerun: scontrol
# requeue, or one task submitted again with its shard given, which beats Slurm's variables:
#   sbatch --array=I render_shards.sbatch OUT_DIR --frames 240 [scene flags...] --shard I/N
# It continues from its first missing or damaged frame.
# OUT_DIR must be a folder every node sees. VKSHADE names the binary if it is not on PATH.
#SBATCH --job-name=vkshade
#SBATCH --array=0-3
#SBATCH --cpus-per-task=1
#SBATCH --output=vkshade-%A_%a.log
set -euo pipefail
out=$1
shift
shard=(--shard auto/auto)
for arg in "$@"; do
    case $arg in --shard | --shard=*) shard=() ;; esac
done
exec "${VKSHADE:-vkshade}" "$@" "${shard[@]}" --resume --quiet --out "$out/shard-$SLURM_ARRAY_TASK_ID"
