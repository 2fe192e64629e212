#!/usr/bin/env bash
# A large `goalcom batch` sweep as a Slurm job array: array task K of N runs shard K/N of the
# plan into its own directory, and a last job (after the array) merges the shards.
#
#   sbatch --array=1-16 scripts/slurm_batch.sh plans/sweep.toml out/sweep
#   # when the array is done (or chain it: see the end of this file):
#   goalcom merge out/sweep/shard-* --out out/sweep
#
# Each task uses the cores Slurm gives it (--cpus-per-task) as --jobs. A task that is killed
# (time limit, preemption) is resumed by submitting the same array again: every shard skips the
# runs already ok in its results.csv and retries the failed ones. Exit code: non-zero if any run
# of the shard failed (its row says why).
#
#SBATCH --job-name=goalcom-batch
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

PLAN=${1:?usage: sbatch --array=1-N scripts/slurm_batch.sh PLAN.toml OUT_DIR}
OUT=${2:?usage: sbatch --array=1-N scripts/slurm_batch.sh PLAN.toml OUT_DIR}
GOALCOM=${GOALCOM:-goalcom}   # e.g. GOALCOM=target/release/goalcom

K=${SLURM_ARRAY_TASK_ID:?not in a Slurm array (use sbatch --array=1-N)}
# The shard count is the array's size; an array that does not start at 1 is a mistake.
N=${SLURM_ARRAY_TASK_COUNT:?not in a Slurm array}
if [[ ${SLURM_ARRAY_TASK_MIN:-1} != 1 || ${SLURM_ARRAY_TASK_MAX:-$N} != "$N" ]]; then
    echo "slurm_batch.sh: use --array=1-N (got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX})" >&2
    exit 2
fi

# Plain progress lines (no terminal) go to the Slurm log.
exec "$GOALCOM" batch --plan "$PLAN" --out "$OUT/shard-$K" \
    --shard "$K/$N" --jobs "${SLURM_CPUS_PER_TASK:-1}"

# To merge automatically after the whole array:
#   jid=$(sbatch --parsable --array=1-16 scripts/slurm_batch.sh plans/sweep.toml out/sweep)
#   sbatch --dependency=afterany:$jid --wrap "goalcom merge out/sweep/shard-* --out out/sweep"
