#!/usr/bin/env bash
# in-uml.sh CMD [ARG...]
#
# Runs CMD inside User-Mode Linux (Debian package user-mode-linux) with the
# host's root file system mounted as hostfs, SocketCAN loaded and vcan0 up,
# in the current directory, and exits with CMD's exit status. For kernels
# without SocketCAN (docs/architecture.md, "Buses").
#
# UML does not hand back its init's exit status, so the guest writes it to a
# file on the host's file system; no status file means the guest failed
# before CMD ran, reported as exit 125. The guest has one CPU and
# UML_MEM (default 256M) of memory; UML_TIMEOUT (default 900 s) bounds the
# whole run.
set -euo pipefail

if [ $# -eq 0 ]; then
  echo "usage: $0 CMD [ARG...]" >&2
  exit 2
fi

uml=$(command -v linux.uml || true)
if [ -z "$uml" ]; then
  echo "in-uml.sh: linux.uml not found (install the user-mode-linux package: scripts/install-deps.sh)" >&2
  exit 125
fi
moddir=$(ls -d /usr/lib/uml/modules/*/ 2>/dev/null | sort -V | tail -n 1)
if [ -z "$moddir" ]; then
  echo "in-uml.sh: no UML modules under /usr/lib/uml/modules" >&2
  exit 125
fi
moddir=${moddir%/}

work=$(mktemp -d /tmp/in-uml.XXXXXX)
# UML keeps its per-run state under $HOME/.uml or TMPDIR; keep it in $work.
cleanup() { rm -rf "$work"; }
trap cleanup EXIT

quoted=$(printf '%q ' "$@")
cat > "$work/init.sh" <<EOF
#!/bin/sh
# PID 1 of the UML guest: mounts, SocketCAN, vcan0, then the command.
export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
export HOME=/root TMPDIR=/tmp IN_UML=1
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mkdir -p /dev/pts /dev/shm
mount -t devpts -o newinstance,ptmxmode=0666 devpts /dev/pts
[ -e /dev/ptmx ] || ln -s pts/ptmx /dev/ptmx
mount -t tmpfs tmpfs /dev/shm
mount -t tmpfs tmpfs /run 2>/dev/null || true
# Unicorn 2.0.1 maps a 1 GiB translation buffer per emulated board, more
# than the guest's memory, and touches only what it translates: without
# overcommit the map fails ("Could not allocate dynamic translator buffer").
echo 1 > /proc/sys/vm/overcommit_memory
fail() { echo "in-uml.sh (guest): \$*" >&2; echo 125 > "$work/status"; poweroff -f; }
for m in kernel/net/can/can.ko kernel/net/can/can-raw.ko \\
         kernel/drivers/net/can/dev/can-dev.ko kernel/drivers/net/can/vcan.ko; do
  insmod "$moddir/\$m" || fail "insmod \$m failed"
done
ip link add dev vcan0 type vcan || fail "cannot create vcan0"
ip link set up vcan0 || fail "cannot bring vcan0 up"
cd $(printf '%q' "$PWD") || fail "cannot enter $PWD"
$quoted
echo \$? > "$work/status"
sync
poweroff -f
EOF
chmod +x "$work/init.sh"

timeout "${UML_TIMEOUT:-900}" "$uml" \
  mem="${UML_MEM:-256M}" root=/dev/root rootfstype=hostfs rootflags=/ rw quiet loglevel=0 \
  init="$work/init.sh" con=null con0=null,fd:1 uml_dir="$work" \
  < /dev/null 2>&1 | tr -d '\r' || true

if [ ! -s "$work/status" ]; then
  echo "in-uml.sh: the UML guest ended before the command finished (no status)" >&2
  exit 125
fi
exit "$(cat "$work/status")"
