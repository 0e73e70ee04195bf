#!/bin/bash
# A sweep over the cores of several nodes with MPI (docs/sweeps.md, "MPI on a cluster"):
#   sbatch examples/sweeps/slurm_mpi.sbatch                       (SWEEP and OUT below, or
#   SWEEP=my_sweep.toml OUT=$PWD/my_sweep sbatch examples/sweeps/slurm_mpi.sbatch)
# One MPI rank per core: rank 0 reads the sweep file, writes the output (OUT must be on a file
# system every node sees only if you want to read it from there: only rank 0 writes) and hands
# out one point at a time to the rank that asks (points differ in cost by orders of magnitude);
# every rank, rank 0 included, computes points. The rows are the same bytes as
# `coulomb2d sweep` on one machine. After a time-out or a node failure, submit the same script
# again: --resume keeps every row already written and computes the rest.
#SBATCH --job-name=coulomb2d-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=%x-%j.log
set -euo pipefail
SWEEP=${SWEEP:-examples/sweeps/elliptic_400.toml}
OUT=${OUT:-$SLURM_SUBMIT_DIR/elliptic_400}
# Debian's OpenMPI is configured --with-slurm: mpirun reads the allocation and starts one rank
# per task. With a Slurm built with PMIx, `srun --mpi=pmix coulomb2d-mpi ...` does the same.
mpirun coulomb2d-mpi sweep "$SWEEP" --out "$OUT" --resume --quiet
