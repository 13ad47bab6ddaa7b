#!/usr/bin/env bash
# One shard of a `raekit sweep` per task of a Slurm job array (SLURM_ARRAY_TASK_ID = shard index,
# 0-based; the array must be 0..N-1 and N = SLURM_ARRAY_TASK_COUNT, or set SHARDS=N).
#
#   jid=$(sbatch --parsable --array=0-9 scripts/slurm_sweep.sh \
#           --orders orders/*.yaml --engines rae,rae-plan --seeds 1-50 --out /shared/sweep1)
#   sbatch --dependency=afterany:$jid --wrap \
#     "raekit sweep --merge /shared/sweep1/shards/* --out /shared/sweep1"
#
# Shard i writes DIR/shards/i (DIR on a filesystem every node sees). --jobs defaults to
# SLURM_CPUS_PER_TASK. Resubmitting the same array resumes every shard (finished runs are
# skipped); afterany (not afterok) so the merge also runs when a shard had run errors.
# RAEKIT selects the binary (default: build/raekit next to scripts/, else raekit on PATH).
#SBATCH --job-name=raekit-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=raekit-sweep-%A_%a.out
set -euo pipefail

die() { echo "slurm_sweep.sh: $*" >&2; exit 2; }

id="${SLURM_ARRAY_TASK_ID:-}"
[[ -n "$id" ]] || die "not an array task: submit with sbatch --array=0-<N-1>"
count="${SHARDS:-${SLURM_ARRAY_TASK_COUNT:-}}"
[[ -n "$count" ]] || die "unknown shard count: set SHARDS=N"
if [[ -n "${SLURM_ARRAY_TASK_MIN:-}" && -z "${SHARDS:-}" ]]; then
  [[ "$SLURM_ARRAY_TASK_MIN" == 0 && "$SLURM_ARRAY_TASK_MAX" == $((count - 1)) ]] ||
    die "the array must be 0-$((count - 1)) without steps (or set SHARDS)"
fi

# The script's own directory (sbatch runs a copy, so prefer the submit directory's scripts/).
here="${SLURM_SUBMIT_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/..}"
raekit="${RAEKIT:-}"
if [[ -z "$raekit" ]]; then
  if [[ -x "$here/build/raekit" ]]; then raekit="$here/build/raekit"
  else raekit=$(command -v raekit) || die "no raekit binary (set RAEKIT)"
  fi
fi

out=""
args=()
have_jobs=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    -o|--out) out="${2:?--out needs a directory}"; shift 2 ;;
    --out=*) out="${1#--out=}"; shift ;;
    -j|--jobs|--jobs=*) have_jobs=1; args+=("$1"); shift ;;
    --shard|--shard=*|--merge|--merge=*) die "$1 is set by this script" ;;
    *) args+=("$1"); shift ;;
  esac
done
[[ -n "$out" ]] || die "the sweep arguments need --out DIR"
[[ $have_jobs == 1 ]] || args+=(--jobs "${SLURM_CPUS_PER_TASK:-1}")

mkdir -p "$out/shards"
exec "$raekit" sweep "${args[@]}" --shard "$id/$count" --out "$out/shards/$id"
