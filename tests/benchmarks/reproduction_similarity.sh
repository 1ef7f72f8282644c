#!/usr/bin/env bash
# Reproduction similarity: per seed, a simulated recording (the paper's subject, 120 s), its own
# model fitted from it, a reproduction generated under its schedule, and a clearly different
# subject; `chaserig compare` of each pair, KS per feature beside the alpha = 0.001 bound
# c sqrt((n_a + n_b) / (n_a n_b)), and the worst over the seeds (the README's headline).
# Usage: tests/benchmarks/reproduction_similarity.sh [BUILD_DIR] [FIRST_SEED] [LAST_SEED]
set -euo pipefail
first="${2:-1}"
last="${3:-10}"
. "$(dirname "$0")/lib.sh" "${1:-build}"
# The same two models as tests/experiments/reproduction_test.cpp.
cat > "$work/other.json" <<'M'
{"t_reaction": 0.30, "reach": {"a": 0.8, "b": 0.25}, "eps_reach": 0.05,
 "eps_target": {"h": 0.2, "c": 0.02, "d": 0.1}}
M
for seed in $(seq "$first" "$last"); do
  ds="$work/ds$seed"
  motion="$ds/sub-rec/ses-01/motion/sub-rec_ses-01_task-chase_tracksys-sim_motion.tsv"
  "$exe" generate --model "$work/paper.json" --seed "$seed" --duration 120 --out "$ds" \
    --subject rec --session 01 > /dev/null
  "$exe" fit "$motion" --out "$ds/fit.json" > /dev/null 2>&1
  "$exe" model fit "$ds/fit.json" --out "$ds/model.json" > /dev/null 2>&1
  "$exe" generate --model "$ds/model.json" --seed $((seed + 1000)) --out "$ds" \
    --events "$ds/sub-rec/ses-01/motion/sub-rec_ses-01_task-chase_events.tsv" \
    --subject repro --session 01 > /dev/null
  "$exe" generate --model "$work/other.json" --seed $((seed + 2000)) --duration 120 \
    --out "$ds" --subject other --session 01 > /dev/null
  "$exe" compare "$ds/sub-rec" "$ds/sub-repro" --json "$work/repro$seed.json" > /dev/null
  "$exe" compare "$ds/sub-rec" "$ds/sub-other" --json "$work/other$seed.json" > /dev/null
done
python3 - "$work" "$first" "$last" <<'PY'
import json, math, sys
work, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
c = math.sqrt(-0.5 * math.log(0.001 / 2))
names = ["duration", "peak_speed", "amplitude", "reaction_time", "endpoint_error", "corrections"]
for kind, worst in (("repro", max), ("other", min)):
    rows = {n: [] for n in names}
    paths = []
    for s in range(first, last + 1):
        j = json.load(open(f"{work}/{kind}{s}.json"))
        for n in names:
            f = j["features"][n]
            rows[n].append((f["ks"], c * math.sqrt((f["n_a"] + f["n_b"]) / (f["n_a"] * f["n_b"]))))
        if j["path"]:
            paths.append((j["path"]["mean_mm"], j["path"]["p95_mm"]))
    label = "recording vs its reproduction (worst: largest KS)" if kind == "repro" else \
            "recording vs another subject (worst: smallest KS)"
    print(f"{label}, seeds {first}-{last}")
    print(f"  {'feature':15s} {'KS':>6s} {'bound':>6s}  below bound")
    for n in names:
        ks, b = worst(rows[n])
        below = sum(k < bb for k, bb in rows[n])
        print(f"  {n:15s} {ks:6.3f} {b:6.3f}  {below}/{len(rows[n])}")
    if paths:
        print(f"  path mean {max(p[0] for p in paths):.1f} mm, p95 {max(p[1] for p in paths):.1f} mm (worst)")
PY
