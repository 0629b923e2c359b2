#!/usr/bin/env python3
"""A stand-in for a real board on a serial device, for `lgmd-rig run
--realtime --board detector=DEV` without hardware.

usage: scripts/board-standin.py DEV -- COMMAND [ARG...]

Makes two PTY pairs and relays bytes between their masters: COMMAND (a host
firmware, free-running: no --lockstep-fd) gets one slave, wherever an
argument holds {tty}; DEV becomes a symlink to the other slave, the
"device" the rig opens as it would /dev/ttyUSB0. Both slaves are raw. When
COMMAND ends, or this script gets SIGTERM/SIGINT (it then ends COMMAND),
the relay closes both masters: the rig's side sees the hang-up a board's
unplugged adapter gives. Exit status: COMMAND's.

  scripts/board-standin.py /tmp/det -- build/bin/lgmd-detector --usart1={tty}:115200 --node-id=2 &
  build/bin/lgmd-rig run hover-push-left --realtime --board detector=/tmp/det
"""
import os
import select
import signal
import subprocess
import sys
import tty


def raw_pair():
    master, slave = os.openpty()
    tty.setraw(slave)
    return master, slave, os.ttyname(slave)


def main(argv):
    if len(argv) < 4 or argv[2] != "--":
        sys.stderr.write(__doc__)
        return 2
    dev, command = argv[1], argv[3:]
    if os.path.lexists(dev) and not os.path.islink(dev):
        sys.stderr.write(f"board-standin: {dev} exists and is not a symlink: not replaced\n")
        return 2
    fw_master, fw_slave, fw_path = raw_pair()
    dev_master, dev_slave, dev_path = raw_pair()
    # Both slaves stay open here too: a master whose slave is not open reads
    # EIO, and neither far end has opened its slave yet.
    command = [a.replace("{tty}", fw_path) for a in command]
    try:
        child = subprocess.Popen(command)
    except OSError as e:
        sys.stderr.write(f"board-standin: cannot start {command[0]}: {e}\n")
        return 2
    if os.path.lexists(dev):
        os.unlink(dev)
    os.symlink(dev_path, dev)
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    print(f"board-standin: {dev} -> {dev_path}; {command[0]} on {fw_path}", flush=True)
    pair = {fw_master: dev_master, dev_master: fw_master}
    try:
        while not stop and child.poll() is None:
            try:
                ready, _, _ = select.select(list(pair), [], [], 0.05)
            except InterruptedError:
                continue
            for fd in ready:
                try:
                    data = os.read(fd, 4096)
                except OSError:
                    continue
                if data:
                    os.write(pair[fd], data)
    finally:
        if child.poll() is None:
            child.terminate()
            try:
                child.wait(5)
            except subprocess.TimeoutExpired:
                child.kill()
                child.wait()
        for fd in (fw_master, dev_master, fw_slave, dev_slave):
            os.close(fd)
        if os.path.islink(dev) and os.readlink(dev) == dev_path:
            os.unlink(dev)
    return child.returncode if child.returncode is not None and child.returncode >= 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
