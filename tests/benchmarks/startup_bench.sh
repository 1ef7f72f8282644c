#!/usr/bin/env bash
# Whole-process CPU (user + sys) and peak RSS of `chaserig version` and of `chaserig fit` on
# simulated 240 Hz sessions of 10 s, 2 min, 10 min and 1 h, and fit's CPU per input second: what a
# user pays, start-up included (README: Start-up and speed). Median of RUNS (default 3) runs.
# Usage: tests/benchmarks/startup_bench.sh [BUILD_DIR] [RUNS] [DURATIONS_S...]
set -euo pipefail
build="${1:-build}"
runs="${2:-3}"
shift $(($# > 2 ? 2 : $#))
durations=("$@")
[ ${#durations[@]} -gt 0 ] || durations=(10 120 600 3600)
exe="$build/experiments/chaserig"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Median over $runs of "user+sys ms, max RSS MiB" of the command in "$@". CPU from the child's
# own rusage (wait4: microseconds, where /usr/bin/time rounds to 10 ms); peak RSS from
# /usr/bin/time in a run of its own, since a child forked from Python starts at Python's RSS.
measure() {
  python3 - "$runs" "$work/rss" "$@" <<'PY'
import os, statistics, sys
runs, rss_file, argv = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
def run(command):
    null = os.open(os.devnull, os.O_WRONLY)
    pid = os.posix_spawn(command[0], command, os.environ,
                         file_actions=[(os.POSIX_SPAWN_DUP2, null, 1), (os.POSIX_SPAWN_DUP2, null, 2)])
    os.close(null)
    _, status, usage = os.wait4(pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(" ".join(command) + ": failed")
    return usage
cpu, rss = [], []
for _ in range(runs):
    usage = run(argv)
    cpu.append((usage.ru_utime + usage.ru_stime) * 1000)
    run(["/usr/bin/time", "-f", "%M", "-o", rss_file] + argv)
    rss.append(int(open(rss_file).read().split()[-1]) / 1024)
print("%.1f %.1f" % (statistics.median(cpu), statistics.median(rss)))
PY
}

printf '%-22s %10s %12s %12s %14s\n' what input_s cpu_ms max_rss_MiB ms_per_input_s
read -r cpu rss < <(measure "$exe" version)
printf '%-22s %10s %12s %12s %14s\n' "chaserig version" - "$cpu" "$rss" -
for d in "${durations[@]}"; do
  "$exe" run --device "sim:?rate=240" --duration "$d" --seed 1 --out "$work/ds" \
    --subject bench --session "d$d" > /dev/null
  motion="$work/ds/sub-bench/ses-d$d/motion/sub-bench_ses-d${d}_task-chase_tracksys-sim_motion.tsv"
  read -r cpu rss < <(measure "$exe" fit "$motion" --out "$work/fit.json")
  printf '%-22s %10s %12s %12s %14.3f\n' "chaserig fit" "$d" "$cpu" "$rss" \
    "$(awk -v c="$cpu" -v d="$d" 'BEGIN {print c / d}')"
done
