#!/usr/bin/env bash
# Builds the libFuzzer targets (clang++, -fsanitize=fuzzer,address,undefined)
# into build-fuzz/: one per protocols/ decoder, and the input loaders
# (fuzz_scenario, fuzz_vehicle, fuzz_lgmd_params). Runs each for
# FUZZ_SECONDS (default 30), or for FUZZ_RUNS executions, seeded from the
# golden vectors in fixtures/golden/ and the shipped scenario, vehicle and
# parameter files. Fails on the first crash, sanitizer report, timeout or
# violated property; the reproducer is left in build-fuzz/crashes/<fuzzer>/
# (replay it with: build-fuzz/bin/<fuzzer> <file>).
#   FUZZ_SECONDS   run time per fuzzer (default 30)
#   FUZZ_RUNS      instead: executions per fuzzer (scripts/fuzz.sh --long: 10^7)
#   FUZZ_BUILD_DIR build folder (default build-fuzz)
#   FUZZ_ONLY      run only the fuzzers whose name contains this
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--long" ]; then FUZZ_RUNS=${FUZZ_RUNS:-10000000}; fi
seconds=${FUZZ_SECONDS:-30}
runs=${FUZZ_RUNS:-}
build=${FUZZ_BUILD_DIR:-build-fuzz}
jobs=${RIG_JOBS:-$(nproc)}

generator=()
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S . -B "$build" "${generator[@]}" -DRIG_FUZZ=ON \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --target fuzzers -j "$jobs"

# Seeds: each golden frame alone, and all of a link's frames back to back.
seeds="$build/seeds"
rm -rf "$seeds"
hex_seeds() {  # <golden .hex file> <fuzzer name>
  local file=$1 dir="$seeds/$2" name bytes
  mkdir -p "$dir"
  while read -r name bytes; do
    case "$name" in ''|'#'*) continue ;; esac
    printf '%b' "$(printf '%s' "$bytes" | sed -E 's/([0-9a-fA-F]{2}) ?/\\x\1/g')" >"$dir/$name"
    cat "$dir/$name" >>"$dir/all"
  done <"$file"
}
candump_seeds() {  # sensor-bus frames as the fuzzer's 14-byte records; log lines for the parser
  local file=$1 rec="$seeds/fuzz_sensor_bus" lines="$seeds/fuzz_candump_log"
  local n=0 ts iface frame id data dlc hex pad
  mkdir -p "$rec" "$lines"
  while read -r ts iface frame; do
    case "$ts" in '('*) ;; *) continue ;; esac
    id=${frame%%#*}
    data=${frame#*#}
    dlc=$((${#data} / 2))
    # flags (bit0 extended), id little-endian, dlc, 8 data bytes
    pad=$(printf '%*s' $((16 - 2 * dlc)) '' | tr ' ' 0)
    hex="01${id:6:2}${id:4:2}${id:2:2}${id:0:2}$(printf '%02x' "$dlc")${data}${pad}"
    printf '%b' "$(printf '%s' "$hex" | sed -E 's/([0-9a-fA-F]{2})/\\x\1/g')" >>"$rec/all"
    printf '%s %s %s' "$ts" "$iface" "$frame" >"$lines/line$((n += 1))"
  done <"$file"
}
hex_seeds fixtures/golden/detector_link.hex fuzz_detector_link
hex_seeds fixtures/golden/telemetry.hex fuzz_telemetry
hex_seeds fixtures/golden/can_record.hex fuzz_can_record
candump_seeds fixtures/golden/sensor_bus.candump
file_seeds() {  # <fuzzer name> <file>...: each file one seed
  local dir="$seeds/$1"
  shift
  mkdir -p "$dir"
  cp "$@" "$dir/"
}
file_seeds fuzz_scenario fixtures/scenarios/*.yaml
file_seeds fuzz_vehicle fixtures/vehicles/*.yaml
file_seeds fuzz_lgmd_params fixtures/lgmd/*.yaml

# ASan keeps freed memory in a quarantine (256 MB by default) to catch a use
# after free; a loader's execution frees a few hundred KB of YAML nodes, so
# the default turns over fresh pages on every input and the page faults cost
# more than the parsing (fuzz_scenario: 2300 -> 3000 inputs per second).
# 8 MB still holds everything one input freed, so a use after free within
# an input is still caught.
export ASAN_OPTIONS=${ASAN_OPTIONS:-quarantine_size_mb=8}

# Run RIG_JOBS fuzzers at a time (each is single-threaded), then report in order.
run_one() {  # <fuzzer>
  local fuzzer=$1 name corpus crashes
  name=$(basename "$fuzzer")
  corpus="$build/corpus/$name"
  crashes="$build/crashes/$name"
  mkdir -p "$corpus" "$crashes" "$seeds/$name"
  local limit=(-max_total_time="$seconds")
  if [ -n "$runs" ]; then limit=(-runs="$runs"); fi
  local t0=$SECONDS
  "$fuzzer" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$crashes/" "$corpus" "$seeds/$name" >"$build/$name.log" 2>&1
  echo $? >"$build/$name.status"
  echo $((SECONDS - t0)) >"$build/$name.seconds"
}
fuzzers=()
for fuzzer in "$build"/bin/fuzz_*; do
  name=$(basename "$fuzzer")
  if [ -n "${FUZZ_ONLY:-}" ] && [[ "$name" != *"$FUZZ_ONLY"* ]]; then continue; fi
  fuzzers+=("$fuzzer")
  rm -f "$build/$name.status"
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  run_one "$fuzzer" &
done
wait || true
if [ ${#fuzzers[@]} -eq 0 ]; then
  echo "fuzz: no fuzzer matched '${FUZZ_ONLY:-}' in $build/bin" >&2
  exit 1
fi

status=0
for fuzzer in "${fuzzers[@]}"; do
  name=$(basename "$fuzzer")
  log="$build/$name.log"
  crashes="$build/crashes/$name"
  if [ "$(cat "$build/$name.status" 2>/dev/null)" = 0 ]; then
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
    done_runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz: $name: ${done_runs:-?} inputs in $(cat "$build/$name.seconds") s, ${cov:-cov: ?}, no crash"
  else
    echo "fuzz: $name FAILED (log: $log, reproducer in $crashes/):" >&2
    grep -E 'ERROR|SUMMARY|Test unit written|runtime error' "$log" >&2 || tail -20 "$log" >&2
    status=1
  fi
done
exit $status
