# Sourced by scripts/fuzz and scripts/sanitize: runs commands one per core at a time, each one's
# output printed whole when it ends (so two at once do not interleave). Not a command itself.
# per_core_run LOG CMD...   starts CMD (a function will do) with its output in LOG
# per_core_wait             waits for all; fails if any of them failed
declare -A per_core_log=()
per_core_failed=0

per_core_finish_one() {  # waits for whichever command ends first
  local pid="" rc=0
  wait -n -p pid || rc=$?
  cat "${per_core_log[$pid]}"
  unset "per_core_log[$pid]"
  [ "$rc" -eq 0 ] || per_core_failed=1
}

per_core_run() {
  local log="$1"
  shift
  [ "${#per_core_log[@]}" -lt "$(nproc)" ] || per_core_finish_one
  "$@" > "$log" 2>&1 &
  per_core_log[$!]="$log"
}

per_core_wait() {
  while [ "${#per_core_log[@]}" -gt 0 ]; do per_core_finish_one; done
  [ "$per_core_failed" -eq 0 ]
}
