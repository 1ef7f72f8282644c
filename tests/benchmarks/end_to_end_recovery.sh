#!/usr/bin/env bash
# End-to-end recovery: a simulated subject (sim: with a known model) recorded for 10 minutes,
# fitted by `chaserig fit` and `chaserig model fit`, the recovered parameters printed beside the
# true ones. Both models keep d identifiable: c differs from h d, so the step at d shows.
# Usage: tests/benchmarks/end_to_end_recovery.sh [BUILD_DIR] [SEEDS]
set -euo pipefail
seeds="${2:-3}"
. "$(dirname "$0")/lib.sh" "${1:-build}"
cat > "$work/brisk.json" <<'M'
{"t_reaction": 0.21, "reach": {"a": 0.25, "b": 0.30}, "eps_reach": 0.06,
 "eps_target": {"h": 0.3, "c": 0.04, "d": 0.08}}
M
printf '%-6s %-5s %8s %8s %8s %9s %7s %7s %7s\n' model seed t_react a b eps_reach h c d
for model in paper brisk; do
  printf '%-6s %-5s %8s %8s %8s %9s %7s %7s %7s\n' "$model" true $(python3 -c "
import json; m=json.load(open('$work/$model.json'))
print(m['t_reaction'], m['reach']['a'], m['reach']['b'], m['eps_reach'], m['eps_target']['h'], m['eps_target']['c'], m['eps_target']['d'])")
  for seed in $(seq 1 "$seeds"); do
    "$exe" run --device "sim:?model=$work/$model.json" --duration 600 --seed "$seed" \
      --out "$work/ds" --subject "$model" --session "s$seed" > /dev/null
    motion="$work/ds/sub-$model/ses-s$seed/motion/sub-${model}_ses-s${seed}_task-chase_tracksys-sim_motion.tsv"
    "$exe" fit "$motion" --out "$work/$model$seed.fit.json" > /dev/null 2>&1
    "$exe" model fit "$work/$model$seed.fit.json" --out "$work/$model$seed.model.json" > /dev/null 2>&1
    printf '%-6s %-5s %8s %8s %8s %9s %7s %7s %7s\n' "$model" "$seed" $(python3 -c "
import json; m=json.load(open('$work/$model$seed.model.json'))
print(*('%.4f' % v for v in (m['t_reaction'], m['reach']['a'], m['reach']['b'], m['eps_reach'], m['eps_target']['h'], m['eps_target']['c'], m['eps_target']['d'])))")
  done
done
