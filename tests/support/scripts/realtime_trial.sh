# Sourced by the realtime trial scripts (bash).

# wait_for_timeline OUT_DIR TENTHS: returns once OUT_DIR/timeline.csv holds
# more than 20 kB (about 2 s of a trial), or after TENTHS tenths of a second.
wait_for_timeline() {
  local i
  for ((i = 0; i < $2; ++i)); do
    [ -f "$1/timeline.csv" ] && [ "$(stat -c %s "$1/timeline.csv")" -gt 20000 ] && return 0
    sleep 0.1
  done
}
