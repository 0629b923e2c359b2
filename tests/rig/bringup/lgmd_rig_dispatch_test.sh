#!/usr/bin/env bash
# lgmd-rig dispatches the bring-up commands and passes their exit status on.
set -u
rig=$1
fail=0
expect() {  # expect STATUS CMD...
  local want=$1; shift
  "$@" >/dev/null 2>&1
  local got=$?
  if [ "$got" -ne "$want" ]; then echo "FAIL: '$*' exited $got, expected $want"; fail=1; fi
}
expect 1 "$rig" probe /nonexistent/ttyUSB9
expect 1 "$rig" monitor /nonexistent/ttyUSB9 --as detector
expect 2 "$rig" monitor /dev/null --as nothing
expect 2 "$rig" replay-link only-one-arg
"$rig" --help | grep -q "probe DEV" || { echo "FAIL: --help does not list probe"; fail=1; }
exit $fail
