#!/usr/bin/env bash
# Rendering a large collection with hatch, the shell way. Each recipe splits the
# sorted work list with --shard K/N, so the pieces are disjoint, cover every model
# and keep the subfolders mirrored in OUT.
#   scripts/batch-example.sh RECIPE IN OUT [N] [hatch options...]
# RECIPE:
#   batch     one process, N models at once (-j N): the simplest, one machine
#   xargs     N processes through find | xargs -P: one machine, no extra tool
#   parallel  N processes through GNU parallel: one machine, with its job log and retries
#   hosts     GNU parallel over ssh (HOSTS="n1,n2"; IN and OUT on a shared file system)
#   slurm     prints the Slurm job-array script (scripts/slurm-batch.sbatch) to submit
# HATCH names the binary (default: hatch on PATH).
set -euo pipefail
recipe="${1:?recipe: batch, xargs, parallel, hosts or slurm}"
in="${2:?input folder}"
out="${3:?output folder}"
n="${4:-$(nproc)}"
shift $(( $# < 4 ? $# : 4 ))
hatch="${HATCH:-hatch}"
mkdir -p "$out"

case "$recipe" in
  batch)
    "$hatch" "$in" -o "$out/" -j "$n" --report "$out/report.json" "$@" ;;
  xargs)
    # One shard per process; each process renders its models one at a time.
    seq 1 "$n" | xargs -P "$n" -I{} "$hatch" "$in" -o "$out/" --shard "{}/$n" -j 1 -q \
      --report "$out/report-{}.json" "$@" ;;
  parallel)
    parallel --halt never --joblog "$out/parallel.log" -j "$n" \
      "$hatch" "$in" -o "$out/" --shard "{}/$n" -j 1 -q --report "$out/report-{}.json" "$@" ::: $(seq 1 "$n") ;;
  hosts)
    # Every host sees IN and OUT at the same paths; --skip-existing makes a rerun after a
    # lost host render only what is missing.
    parallel --sshlogin "${HOSTS:?HOSTS=host1,host2}" --workdir "$PWD" -j 1 \
      "$hatch" "$in" -o "$out/" --shard "{}/$n" --skip-existing -q --report "$out/report-{}.json" "$@" \
      ::: $(seq 1 "$n") ;;
  slurm)
    cat "$(dirname "$0")/slurm-batch.sbatch" ;;
  *)
    echo "batch-example: unknown recipe '$recipe'" >&2; exit 2 ;;
esac
