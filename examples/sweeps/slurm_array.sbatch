#!/bin/bash
# A sweep as a Slurm job array without MPI (docs/sweeps.md, "Job arrays without MPI"): task i of
# N runs the i-th contiguous block of points on the cores of its node; when every task is done,
#   examples/sweeps/merge_shards.sh $OUT 16 $OUT
# joins the shards into the output of the whole sweep (the same bytes as one unsharded run).
#   SWEEP=my_sweep.toml OUT=$PWD/my_sweep sbatch examples/sweeps/slurm_array.sbatch
# A task that timed out: resubmit it alone (sbatch --array=7 ...); --resume keeps its rows.
#SBATCH --job-name=coulomb2d-shards
#SBATCH --array=0-15
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=16
#SBATCH --time=02:00:00
#SBATCH --output=%x-%A_%a.log
set -euo pipefail
SWEEP=${SWEEP:-examples/sweeps/elliptic_400.toml}
OUT=${OUT:-$SLURM_SUBMIT_DIR/elliptic_400}
N=${SLURM_ARRAY_TASK_COUNT}
coulomb2d sweep "$SWEEP" --shard "$SLURM_ARRAY_TASK_ID/$N" --threads "$SLURM_CPUS_PER_TASK" \
  --out "$OUT.shard-$SLURM_ARRAY_TASK_ID-of-$N" --resume --quiet
