#!/usr/bin/env bash
# Installs node-mavlink (a MAVLink library independent of this repository,
# pinned) from the npm registry into the build folder, once, then runs a
# node script that decodes the rig's MAVLink with it:
#   mavlink_decode_test.sh NPM_DIR SCRIPT.cjs ARGS...
# runs `node SCRIPT.cjs NODE_MODULES_DIR ARGS...`.
set -euo pipefail
npm_dir=$1
script=$2
shift 2
command -v node >/dev/null || { echo "node not found (scripts/install-deps.sh installs nodejs and npm)" >&2; exit 1; }
if [ ! -f "$npm_dir/node_modules/node-mavlink/package.json" ]; then
  mkdir -p "$npm_dir"
  npm install --prefix "$npm_dir" --no-audit --no-fund --no-save node-mavlink@2.3.0 >&2
fi
exec node "$script" "$npm_dir/node_modules" "$@"
