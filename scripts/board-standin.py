#!/usr/bin/env python3
"""A stand-in for a real board on serial devices, for `lgmd-rig run
--realtime --board detector=DEV` (or fc=DEV,console=DEV2,can=IFACE)
without hardware. scripts/board-standin.sh picks the command for a
detector or an FC and prints what it presents.

usage: scripts/board-standin.py [--start-on-input] DEV [DEV...] -- COMMAND [ARG...]

For each DEV, makes two PTY pairs and relays bytes between their masters:
COMMAND (a host firmware, free-running: no --lockstep-fd) gets one slave,
wherever an argument holds {ttyK} for the K-th DEV ({tty} is {tty1}); DEV
becomes a symlink to the other slave, the "device" the rig opens as it
would /dev/ttyUSB0. All slaves are raw. When COMMAND ends, or this script
gets SIGTERM/SIGINT (it then ends COMMAND), the relay closes every master:
the rig's side sees the hang-up a board's unplugged adapter gives. Exit
status: COMMAND's.

--start-on-input starts COMMAND only when the first byte arrives from a
device's side (the rig has opened it and written), as a board reset when
the rig attaches: a firmware that probes its sensors at boot (the HIL FC
image, or the host FC on a SocketCAN bus) finds them served. Bytes that
arrive before are held in its PTYs until it reads them.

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


def substitute(arg, fw_paths):
    arg = arg.replace("{tty}", fw_paths[0])
    for k, path in enumerate(fw_paths, 1):
        arg = arg.replace("{tty%d}" % k, path)
    return arg


def main(argv):
    args = argv[1:]
    start_on_input = bool(args) and args[0] == "--start-on-input"
    if start_on_input:
        args = args[1:]
    if "--" not in args:
        sys.stderr.write(__doc__)
        return 2
    cut = args.index("--")
    devs, command = args[:cut], args[cut + 1:]
    if not devs or not command:
        sys.stderr.write(__doc__)
        return 2
    for dev in devs:
        if os.path.lexists(dev) and not os.path.islink(dev):
            sys.stderr.write(f"board-standin: {dev} exists and is not a symlink: not replaced\n")
            return 2
    if len(set(devs)) != len(devs):
        sys.stderr.write("board-standin: a device is named twice\n")
        return 2
    fds, fw_paths, dev_paths, pair = [], [], [], {}
    for _ in devs:
        fw_master, fw_slave, fw_path = raw_pair()
        dev_master, dev_slave, dev_path = raw_pair()
        # Both slaves stay open here too: a master whose slave is not open
        # reads EIO, and neither far end has opened its slave yet.
        fds += [fw_master, fw_slave, dev_master, dev_slave]
        fw_paths.append(fw_path)
        dev_paths.append(dev_path)
        pair[fw_master] = dev_master
        pair[dev_master] = fw_master
    dev_masters = set(fds[i + 2] for i in range(0, len(fds), 4))  # the rig's sides
    command = [substitute(a, fw_paths) for a in command]
    child = None

    def start():
        try:
            return subprocess.Popen(command)
        except OSError as e:
            sys.stderr.write(f"board-standin: cannot start {command[0]}: {e}\n")
            return None

    if not start_on_input:
        child = start()
        if child is None:
            return 2
    for dev, dev_path in zip(devs, dev_paths):
        if os.path.lexists(dev):
            os.unlink(dev)
        os.symlink(dev_path, dev)
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    for dev, dev_path, fw_path in zip(devs, dev_paths, fw_paths):
        print(f"board-standin: {dev} -> {dev_path}; {command[0]} on {fw_path}", flush=True)
    if child is None:
        print(f"board-standin: {command[0]} starts at the first byte from a device's side", flush=True)
    status = 0
    try:
        while not stop and (child is None or child.poll() is None):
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
                    if child is None and fd in dev_masters:
                        child = start()
                        if child is None:
                            status = 2
                            stop.append(1)
                            break
    finally:
        if child is not None and child.poll() is None:
            child.terminate()
            try:
                child.wait(5)
            except subprocess.TimeoutExpired:
                child.kill()
                child.wait()
        for fd in fds:
            os.close(fd)
        for dev, dev_path in zip(devs, dev_paths):
            if os.path.islink(dev) and os.readlink(dev) == dev_path:
                os.unlink(dev)
    if child is None:
        return status
    return child.returncode if child.returncode is not None and child.returncode >= 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
