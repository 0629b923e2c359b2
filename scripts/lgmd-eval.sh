#!/usr/bin/env bash
# The C-LGMD evaluation on generated stimuli (docs/lgmd.md, "Evaluation").
#
#   scripts/lgmd-eval.sh [validation|training|both] [--keep DIR] [PARAMS.yaml ...]
#
# Writes the set's manifest (lgmd-eval make-set), renders every stimulus with
# lgmd-stimgen into a temporary folder (FFV1 AVIs, removed afterwards unless
# --keep DIR), and prints, for the library default (lgmd::Params{}), the
# paper's plain spike rule (fixtures/lgmd/eval/paper-spikes*.yaml), the
# former library default (old-default.yaml), the detector's flight
# parameters (fixtures/lgmd/detector-flight.yaml), the sustained_rise
# candidate and any PARAMS files given: approaches detected, led by
# the right subfield, escapes away (opposite side) and not toward the object,
# false alarms on distractors, mean and least warning time (time to contact
# at confirmation). Default set: validation. A few minutes on 2 cores.
set -euo pipefail
bin=${RIG_BIN_DIR:-build/bin}
here=$(cd "$(dirname "$0")/.." && pwd)
sets=validation keep="" extra=()
while [ $# -gt 0 ]; do
  case $1 in
    validation|training) sets=$1 ;;
    both) sets="training validation" ;;
    --keep) keep=${2:?--keep needs a folder}; shift ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) [ -f "$1" ] || { echo "lgmd-eval.sh: no parameter file '$1'" >&2; exit 2; }; extra+=(--params "$1") ;;
  esac
  shift
done
for tool in lgmd-eval lgmd-stimgen; do
  [ -x "$bin/$tool" ] || { echo "lgmd-eval.sh: $bin/$tool not found (cmake --build build --target $tool)" >&2; exit 1; }
done
if [ -n "$keep" ]; then work=$keep; mkdir -p "$work"; else work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; fi
for set in $sets; do
  mkdir -p "$work/$set"
  "$bin/lgmd-eval" make-set "$set" --out "$work/$set.txt"
  n=0
  while IFS=$'\t' read -r name args; do
    # shellcheck disable=SC2086  # args is a list of options
    "$bin/lgmd-stimgen" $args --out "$work/$set/$name.avi" > /dev/null
    n=$((n + 1))
  done < "$work/$set.txt"
  echo "== $set: $n stimuli rendered by lgmd-stimgen into $work/$set"
  "$bin/lgmd-eval" run --set "$work/$set.txt" --videos "$work/$set" \
    --params default=default \
    --params paper-spikes="$here/fixtures/lgmd/eval/paper-spikes.yaml" \
    --params paper-spikes-ts60="$here/fixtures/lgmd/eval/paper-spikes-ts60.yaml" \
    --params old-default="$here/fixtures/lgmd/eval/old-default.yaml" \
    --params detector-flight="$here/fixtures/lgmd/detector-flight.yaml" \
    --params sustained-rise="$here/fixtures/lgmd/eval/sustained-rise.yaml" \
    "${extra[@]}"
done
