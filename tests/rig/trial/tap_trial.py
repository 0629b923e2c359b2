#!/usr/bin/env python3
"""lgmd-rig run --tap detector_fc=PATH: the link's bytes, live, read-only.

The rig prints the tap's path and PTY before the first quantum. A reader
that opens it then and reads throughout gets exactly the bytes the link
delivered to the FC (link_detector_fc.log's delivered= fields, in order),
and verdict.json counts them with none dropped. A reader that opens the
tap and never reads does not hold the trial up or fail it: the tap keeps
LinkTap's 4095 bytes and counts the rest as dropped; the trial's logs are
the same as without a tap. A link that does not exist, or a path that is
not a symlink, is refused by name.

usage: tap_trial.py LGMD_RIG WORKDIR
"""
import json
import os
import re
import select
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "support", "scripts"))
from trial_checks import Checks, fresh_workdir, hover_scenario  # noqa: E402

rig, work = sys.argv[1], fresh_workdir(sys.argv[2])
checks = Checks()
check = checks.check
scenario = hover_scenario(work, "tap-hover", seed=3)


def args(name, *extra):
    return [rig, "run", scenario, "--save-camera-every", "0", "--out", os.path.join(work, name), *extra]


def run_with_tap(name, read):
    """Runs with a tap; what a reader that opened it at the start got."""
    tap = os.path.join(work, name + ".tap")
    proc = subprocess.Popen(args(name, "--tap", f"detector_fc={tap}"), stdout=subprocess.PIPE, text=True)
    fd, got, lines = None, bytearray(), []
    for line in proc.stdout:  # the links are announced before the first quantum
        lines.append(line)
        if line.startswith("link detector_fc:"):
            check(f"{name}: the announcement names the tap: {line!r}", f"tap {tap} -> /dev/pts/" in line)
            fd = os.open(tap, os.O_RDONLY | os.O_NOCTTY | os.O_NONBLOCK)
            break
    if fd is None:
        checks.fail(f"{name}: no tap announced: {lines}")
    while fd is not None and read:
        # Reads while the trial runs; the PTY hangs up (EIO) when the rig ends.
        ready = select.select([fd], [], [], 0.05)[0]
        if ready:
            try:
                chunk = os.read(fd, 65536)
            except OSError:
                break
            if not chunk:
                break
            got += chunk
        elif proc.poll() is not None:
            break
    lines += proc.stdout.readlines()
    proc.wait()
    if fd is not None:
        os.close(fd)
    print("".join(lines), end="")
    check(f"{name}: the tap's symlink is left behind", not os.path.lexists(tap))
    return proc.returncode, json.load(open(os.path.join(work, name, "verdict.json"))), bytes(got)


def delivered(name):
    log = open(os.path.join(work, name, "link_detector_fc.log")).read()
    return bytes.fromhex("".join(re.findall(r"^\S+ detector>fc .*?delivered=([0-9a-f]*)", log, re.M)))


status, v, got = run_with_tap("read", read=True)
c = v["counters"]
check(f"read: exit status {status}, result {v['result']}", status == 0 and v["result"] == "pass")
line = delivered("read")
check(f"read: {len(got)} bytes read, verdict counts {c.get('tap_detector_fc_bytes')}",
      len(got) == c.get("tap_detector_fc_bytes") and len(got) > 4095)
check(f"read: {c.get('tap_detector_fc_dropped_bytes')} dropped", c.get("tap_detector_fc_dropped_bytes") == 0)
check(f"read: the tap's {len(got)} bytes are not the first bytes the link delivered ({len(line)})",
      got == line[:len(got)] and len(line) - len(got) < 64)

status, v, _ = run_with_tap("stalled", read=False)
c = v["counters"]
check(f"stalled: exit status {status}, result {v['result']}", status == 0 and v["result"] == "pass")
check(f"stalled: {c.get('tap_detector_fc_bytes')} taken (the tap holds 4095)", c.get("tap_detector_fc_bytes") == 4095)
check(f"stalled: {c.get('tap_detector_fc_dropped_bytes')} dropped",
      c.get("tap_detector_fc_dropped_bytes", 0) > 0 and
      c["tap_detector_fc_bytes"] + c["tap_detector_fc_dropped_bytes"] == len(delivered("stalled")))

# The tap changes nothing in the trial.
subprocess.run(args("plain"), stdout=subprocess.DEVNULL, check=False)
for log in ("link_detector_fc.log", "timeline.csv", "ground_station.csv", "sensor_bus_fc.candump"):
    check(f"{log} differs with a tap", open(os.path.join(work, "plain", log), "rb").read() ==
          open(os.path.join(work, "stalled", log), "rb").read())

for bad, want in ((f"radio={work}/r", "no link 'radio'"), (f"detector_fc={scenario}", "other than a symlink"),
                  ("detector_fc", "expected LINK=PATH")):
    r = subprocess.run(args("bad", "--tap", bad), capture_output=True, text=True)
    check(f"--tap {bad}: exit {r.returncode}, stderr {r.stderr!r}", r.returncode != 0 and want in r.stderr)

checks.finish(f"tap: {len(got)} bytes read live")
