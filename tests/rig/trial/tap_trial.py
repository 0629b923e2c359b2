#!/usr/bin/env python3
"""lgmd-rig run --tap detector_fc=PATH: the link's bytes, live, read-only.

The rig prints the tap's path and PTY before the first quantum. A reader
that opens it then and reads throughout gets exactly the bytes the link
delivered to the FC (link_detector_fc.log's delivered= fields, in order),
and verdict.json counts them with none dropped. A reader that opens the
tap and never reads does not hold the trial up or fail it: the tap keeps
LinkTap's 4095 bytes and counts the rest as dropped; the trial's logs are
the same as without a tap. `lgmd-rig monitor` reading the tap live
decodes every detector frame the FC decoded, with zero bad frames on a
clean link, and counts bad frames on a faulty one; on the radio's tap
(`--tap radio=PATH`) it decodes every telemetry packet the ground station
decoded. A link that does not exist, a second tap on one link, or a path
that is not a symlink, is refused by name.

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


def args(name, *extra, scenario_path=scenario):
    return [rig, "run", scenario_path, "--save-camera-every", "0", "--out", os.path.join(work, name), *extra]


def run_with_tap(name, read, link="detector_fc", scenario_path=scenario):
    """Runs with a tap on `link`; what a reader that opened it at the start got."""
    tap = os.path.join(work, name + ".tap")
    proc = subprocess.Popen(args(name, "--tap", f"{link}={tap}", scenario_path=scenario_path),
                            stdout=subprocess.PIPE, text=True)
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


def delivered(name, direction="detector>fc"):
    log = open(os.path.join(work, name, "link_detector_fc.log")).read()
    return bytes.fromhex("".join(re.findall(r"^\S+ " + direction + r" .*?delivered=([0-9a-f]*)", log, re.M)))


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



def monitored(name, scenario_path):
    """Runs with both taps, each read live and relayed into lgmd-rig monitor.

    lgmd-rig monitor discards what a device held before it opened it (stale
    bytes), so a monitor started on the tap itself would miss the trial's
    first frames. Here each tap is opened as soon as the rig announces it and
    its bytes are relayed, as they come, into a FIFO that a monitor started
    before the trial reads: the monitor decodes exactly the tap's bytes,
    live. Returns the exit status, the verdict and each monitor's (good, bad).
    """
    links = {"detector_fc": "detector", "radio": "telemetry"}
    taps = {link: os.path.join(work, f"{name}.{link}.tap") for link in links}
    monitors, fifo_fds = {}, {}
    for link, kind in links.items():
        fifo = os.path.join(work, f"{name}.{link}.fifo")
        if os.path.exists(fifo):
            os.unlink(fifo)
        os.mkfifo(fifo)
        monitors[link] = subprocess.Popen([rig, "monitor", fifo, "--as", kind],
                                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        fifo_fds[link] = os.open(fifo, os.O_WRONLY)  # returns once the monitor has it open
    cmd = [rig, "run", scenario_path, "--save-camera-every", "0", "--out", os.path.join(work, name)]
    for link, path in taps.items():
        cmd += ["--tap", f"{link}={path}"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True)
    tap_fds, lines = {}, []
    for line in proc.stdout:
        lines.append(line)
        for link in links:
            if line.startswith(f"link {link}:") and f"tap {taps[link]} -> " in line:
                tap_fds[os.open(taps[link], os.O_RDONLY | os.O_NOCTTY | os.O_NONBLOCK)] = link
        if len(tap_fds) == len(links):
            break
    check(f"{name}: both taps announced: {lines[:3]}", len(tap_fds) == len(links))
    while tap_fds:
        for fd in select.select(list(tap_fds), [], [], 0.05)[0]:
            try:
                chunk = os.read(fd, 65536)
            except OSError:
                chunk = b""  # EIO: the rig ended and closed the tap
            if chunk:
                os.write(fifo_fds[tap_fds[fd]], chunk)
            else:
                os.close(fd)
                os.close(fifo_fds.pop(tap_fds.pop(fd)))
    for fd in fifo_fds.values():
        os.close(fd)
    lines += proc.stdout.readlines()
    proc.wait()
    summaries = {}
    for link, m in monitors.items():
        try:
            out, err = m.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            m.kill()
            out, err = m.communicate()
        found = re.search(r"^# \w+: (\d+) good, (\d+) bad frames", out, re.M)
        summaries[link] = (int(found.group(1)), int(found.group(2))) if found else None
        check(f"{name}: monitor on the {link} tap ended when the tap closed: exit {m.returncode}, {err[-300:]!r}",
              m.returncode in (0, 3, 4) and found is not None)
    return proc.returncode, json.load(open(os.path.join(work, name, "verdict.json"))), summaries


status, v, seen = monitored("monitored", scenario)
c = v["counters"]
check(f"monitored: exit status {status}, result {v['result']}", status == 0 and v["result"] == "pass")
det, radio = seen.get("detector_fc"), seen.get("radio")
sent = sum(c.get(f"detector_link_{k}_decoded", 0) for k in ("results", "heartbeats", "param_acks"))
# The tap is after the line, the rig's own decoder before it: a frame still
# on the wire when the trial ends is in one count and not the other.
check(f"monitored: monitor decoded {det} detector frames (good, bad) on a clean link; the detector sent {sent}",
      det is not None and det[1] == 0 and sent - 1 <= det[0] <= sent and sent > 0)
check(f"monitored: monitor decoded {radio} telemetry frames; the ground station decoded "
      f"{c.get('telemetry_packets')} packets, {c.get('telemetry_undecodable')} undecodable",
      radio is not None and radio[0] == c.get("telemetry_packets") and radio[1] == 0 and
      c.get("tap_radio_dropped_bytes") == 0)

print(f"monitored: monitor on the taps: detector {det}, telemetry {radio} (good, bad); detector sent {sent}, "
      f"station decoded {c.get('telemetry_packets')}")

# The link's other direction: what the detector's USART receives (here the
# scenario's parameter set, the only thing the FC end sends in a trial).
with_params = os.path.join(work, "params.yaml")
with open(with_params, "w") as f:
    f.write("name: tap-params\nduration_s: 2\nseed: 4\n"
            "mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}\n"
            "lgmd: {params: {t_s: 28}}\n")
status, v, back = run_with_tap("reverse", read=True, link="fc_detector", scenario_path=with_params)
c = v["counters"]
check(f"reverse: exit status {status}, result {v['result']}", status == 0 and v["result"] == "pass")
sent_back = delivered("reverse", "fc>detector")
check(f"reverse: {len(back)} bytes read, {len(sent_back)} delivered to the detector, verdict counts "
      f"{c.get('tap_fc_detector_bytes')}", back == sent_back and len(back) > 0 and
      c.get("tap_fc_detector_bytes") == len(back))
check(f"reverse: the detector acknowledged the set: {v.get('lgmd_params')}", v.get("lgmd_params") is not None)

faulty = os.path.join(work, "faulty.yaml")
with open(faulty, "w") as f:
    f.write("name: tap-faulty\nduration_s: 3\nseed: 5\n"
            "mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}\n"
            "links:\n  detector_fc:\n    faults: {bit_error_rate: 1.0e-3}\n")
status, v, seen = monitored("faulty", faulty)
det = seen.get("detector_fc")
check(f"faulty: monitor counted {det} (good, bad) detector frames on a link with bit errors",
      det is not None and det[0] > 0 and det[1] > 0)
print(f"faulty: monitor on the detector tap: {det} (good, bad); the FC counted "
      f"{v['counters'].get('fc_reported_link_crc_errors')} CRC errors")

for bad, want in ((f"uart9={work}/r", "no link 'uart9'"), (f"detector_fc={scenario}", "other than a symlink"),
                  ("detector_fc", "expected LINK=PATH")):
    r = subprocess.run(args("bad", "--tap", bad), capture_output=True, text=True)
    check(f"--tap {bad}: exit {r.returncode}, stderr {r.stderr!r}", r.returncode != 0 and want in r.stderr)
r = subprocess.run(args("bad", "--tap", f"radio={work}/r1", "--tap", f"radio={work}/r2"), capture_output=True, text=True)
check(f"two taps on the radio: exit {r.returncode}, stderr {r.stderr!r}",
      r.returncode != 0 and "already has a tap" in r.stderr)

checks.finish(f"tap: {len(got)} bytes read live")
