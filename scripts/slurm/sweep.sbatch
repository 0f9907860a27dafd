#!/bin/bash
#SBATCH --job-name=fleet-sweep --array=1-8 --cpus-per-task=2 --time=01:00:00
#SBATCH --output=sweeps/slurm-%A_%a.out
# One shard of a Fleet sweep: array task K of N runs `fleet sweep --shard K/N` on the task's
# cores; re-submitting resumes unfinished shards. Submit from the repository's root:
#   jid=$(sbatch --parsable scripts/slurm/sweep.sbatch)
#   sbatch --dependency=afterok:$jid --output=sweeps/slurm-merge-%j.out --wrap \
#       'build/fleet sweep-merge sweeps/turn_idle/shard_* --out sweeps/turn_idle/all'
# The environment may change what is swept (sbatch passes it on): FLEET (the binary),
# SWEEP_WORLD, SWEEP_TURN, SWEEP_IDLE (the two --param specs) and SWEEP_OUT.
set -euo pipefail
fleet=${FLEET:-build/fleet}
out=${SWEEP_OUT:-sweeps/turn_idle}
"$fleet" sweep "${SWEEP_WORLD:-worlds/warehouse.yaml}" \
  --param "weights.turn=${SWEEP_TURN:-0:2:0.1}" \
  --param "coordination.idle=${SWEEP_IDLE:-0:5:0.5}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-plots \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --out "$out/shard_$SLURM_ARRAY_TASK_ID"
