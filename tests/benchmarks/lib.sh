# Sourced by the benchmark scripts: the chaserig under test ($exe), a scratch folder removed at
# exit ($work) and the paper's subject as a model file ($work/paper.json).
# Usage: . "$(dirname "$0")/lib.sh" BUILD_DIR
exe="${1:-build}/experiments/chaserig"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/paper.json" <<'M'
{"t_reaction": 0.155, "reach": {"a": 0.4008, "b": 0.3637}, "eps_reach": 0.13,
 "eps_target": {"h": 0.5, "c": 0.05, "d": 0.05}}
M
