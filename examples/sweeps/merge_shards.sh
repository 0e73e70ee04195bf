#!/bin/sh
# Joins the outputs of `coulomb2d sweep ... --shard i/N` (i = 0 ... N-1) into one sweep output:
# STEM.csv (the header once, then every shard's rows in shard order) and STEM.jsonl. The result is
# the same bytes as the unsharded sweep's (docs/sweeps.md, "Job arrays without MPI").
#   merge_shards.sh SHARD_STEM N OUT_STEM
# where shard i's files are SHARD_STEM.shard-i-of-N.csv/.jsonl (the default names of --shard).
# Refuses to merge when a shard is missing or still has a .pending file (it did not finish).
set -eu
if [ $# -ne 3 ]; then
  echo "usage: $0 SHARD_STEM N OUT_STEM" >&2
  exit 2
fi
stem=$1
n=$2
out=$3
i=0
while [ "$i" -lt "$n" ]; do
  s="$stem.shard-$i-of-$n"
  for f in "$s.csv" "$s.jsonl"; do
    [ -f "$f" ] || { echo "error: $f: missing (shard $i of $n)" >&2; exit 2; }
  done
  [ ! -e "$s.pending" ] || { echo "error: $s.pending: shard $i did not finish (rerun it with --resume)" >&2; exit 2; }
  i=$((i + 1))
done
head -n 1 "$stem.shard-0-of-$n.csv" > "$out.csv.tmp"
: > "$out.jsonl.tmp"
i=0
while [ "$i" -lt "$n" ]; do
  s="$stem.shard-$i-of-$n"
  if [ "$(head -n 1 "$s.csv")" != "$(head -n 1 "$out.csv.tmp")" ]; then
    echo "error: $s.csv: its header differs from shard 0's (another sweep)" >&2
    rm -f "$out.csv.tmp" "$out.jsonl.tmp"
    exit 2
  fi
  tail -n +2 "$s.csv" >> "$out.csv.tmp"
  cat "$s.jsonl" >> "$out.jsonl.tmp"
  i=$((i + 1))
done
mv "$out.csv.tmp" "$out.csv"
mv "$out.jsonl.tmp" "$out.jsonl"
echo "$out.csv, $out.jsonl: $(($(wc -l < "$out.jsonl"))) rows from $n shards"
