#!/usr/bin/env python3
"""lgmd-rig run --mavlink-udp PORT: the ground station's telemetry, live.

A short hovering trial sends to a UDP socket this script binds on
127.0.0.1. Every datagram must be one MAVLink v2 frame that this script's
own decoder (the framing and X.25 CRC written here from the MAVLink spec,
not the rig's encoder) accepts, from system 1 / component 1 with no gap in
the sequence numbers; HEARTBEAT, SYS_STATUS, ATTITUDE, LOCAL_POSITION_NED
and the four C-LGMD potentials as NAMED_VALUE_FLOAT must all be there, the
potentials equal to the lgmd rows of ground_station.csv; verdict.json must
count every datagram as sent. The same scenario and seed sent again give
the same bytes. With nobody listening on the port the trial still passes
and verdict.json counts the refused datagrams.

usage: mavlink_udp_trial.py LGMD_RIG WORKDIR
"""
import csv
import json
import os
import select
import socket
import struct
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "support", "scripts"))
from trial_checks import Checks, fresh_workdir, hover_scenario  # noqa: E402

rig, work = sys.argv[1], fresh_workdir(sys.argv[2])
checks = Checks()
check = checks.check
scenario = hover_scenario(work, "mavlink-hover", seed=5)

# common.xml: CRC_EXTRA and full payload length of each message the rig sends.
MESSAGES = {0: ("HEARTBEAT", 50, 9), 1: ("SYS_STATUS", 124, 31), 30: ("ATTITUDE", 39, 28),
            32: ("LOCAL_POSITION_NED", 185, 28), 251: ("NAMED_VALUE_FLOAT", 170, 18)}


def x25(data, crc=0xFFFF):
    for b in data:
        tmp = (b ^ crc) & 0xFF
        tmp = (tmp ^ (tmp << 4)) & 0xFF
        crc = ((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4)) & 0xFFFF
    return crc


def decode(d):
    """(msgid, seq, payload zero-extended to its full length) or a reason."""
    if len(d) < 12 or d[0] != 0xFD:
        return f"not a v2 frame: {d[:4].hex()}"
    n, incompat, _compat, seq, sysid, compid = d[1:7]
    msgid = d[7] | d[8] << 8 | d[9] << 16
    if len(d) != 12 + n:
        return f"datagram {len(d)} bytes, frame {12 + n}: one frame per datagram expected"
    if incompat != 0 or (sysid, compid) != (1, 1):
        return f"incompat {incompat}, sysid {sysid}, compid {compid}"
    if msgid not in MESSAGES:
        return f"unexpected message id {msgid}"
    _name, extra, full = MESSAGES[msgid]
    if struct.unpack_from("<H", d, 10 + n)[0] != x25(bytes([extra]), x25(d[1:10 + n])):
        return f"bad CRC on message {msgid}"
    return msgid, seq, d[10:10 + n] + bytes(full - n)


def run(name, port, listener):
    """Runs the trial; the datagrams the listener received, in order."""
    out = os.path.join(work, name)
    cmd = [rig, "run", scenario, "--duration-s", "3", "--save-camera-every", "0", "--out", out,
           "--mavlink-udp", str(port)]
    got = []
    with open(out + ".txt", "w") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        while True:
            done = proc.poll() is not None
            if listener is not None:
                # Read while it runs: 3 s of telemetry is more than a default
                # receive buffer holds.
                while select.select([listener], [], [], 0 if done else 0.05)[0]:
                    got.append(listener.recv(4096))
            elif not done:
                proc.wait()
                done = True
            if done:
                break
    print(open(out + ".txt").read(), end="")
    return proc.returncode, json.load(open(os.path.join(out, "verdict.json"))), got


def listener():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 22)
    s.bind(("127.0.0.1", 0))
    return s, s.getsockname()[1]


sock, port = listener()
status, verdict, datagrams = run("live", port, sock)
check(f"live trial exit status {status}", status == 0 and verdict["result"] == "pass")
c = verdict["counters"]
check(f"verdict counts {c.get('mavlink_udp_datagrams_sent')} sent, {len(datagrams)} received",
      c.get("mavlink_udp_datagrams_sent") == len(datagrams) and len(datagrams) > 100)
check(f"verdict counts {c.get('mavlink_udp_datagrams_failed')} failed with a listener",
      c.get("mavlink_udp_datagrams_failed") == 0)

seen = {}
potentials = []  # [(time_boot_ms, {name: value})] from the NAMED_VALUE_FLOATs
last_seq = None
for i, d in enumerate(datagrams):
    r = decode(d)
    if isinstance(r, str):
        checks.fail(f"datagram {i}: {r}")
        continue
    msgid, seq, p = r
    check(f"datagram {i}: seq {seq} after {last_seq}", last_seq is None or seq == (last_seq + 1) % 256)
    last_seq = seq
    seen[msgid] = seen.get(msgid, 0) + 1
    if msgid == 251:
        t_ms, value = struct.unpack_from("<If", p)
        name = p[8:18].rstrip(b"\0").decode()
        if name.startswith("lgmd_"):
            if name == "lgmd_u":
                potentials.append((t_ms, {}))
            check(f"datagram {i}: {name} outside a run of four", potentials and name not in potentials[-1][1])
            if potentials:
                potentials[-1][1][name] = value
    elif msgid == 0:
        check(f"datagram {i}: HEARTBEAT type {p[4]} (quadrotor is 2)", p[4] == 2)
for msgid, (name, _e, _n) in MESSAGES.items():
    check(f"no {name} received", seen.get(msgid, 0) > 0)
check("no potentials received", potentials)
check("a run of potentials lacks one of lgmd_u/d/l/r",
      all(set(v) == {"lgmd_u", "lgmd_d", "lgmd_l", "lgmd_r"} for _t, v in potentials))

# The potentials are the FC's lgmd telemetry, as the ground-station log has it.
with open(os.path.join(work, "live", "ground_station.csv"), newline="") as f:
    rows = [r for r in csv.DictReader(f) if r["kind"] == "lgmd"]
check(f"{len(rows)} lgmd rows in ground_station.csv, {len(potentials)} runs of potentials sent",
      len(rows) == len(potentials))
for row, (t_ms, v) in zip(rows, potentials):
    check(f"time_boot_ms {t_ms} vs the row's time_ms {row['time_ms']}", int(row["time_ms"]) == t_ms)
    for k in "udlr":
        want = struct.unpack("<f", struct.pack("<f", float(row[f"{k}_potential"])))[0]
        check(f"lgmd_{k} {v.get('lgmd_' + k)} vs {want} at {t_ms} ms", v.get("lgmd_" + k) == want)

# Simulated time stamps everything: the same scenario and seed send the same bytes.
sock2, port2 = listener()
_status, _verdict, again = run("again", port2, sock2)
check("a second run sent other bytes", again == datagrams)

# Nobody listening: the trial is not held up or failed, the refusals are counted.
sock2.close()
status, verdict, _ = run("nobody", port2, None)
c = verdict["counters"]
check(f"trial with nobody listening: exit status {status}", status == 0 and verdict["result"] == "pass")
check(f"nobody listening: {c.get('mavlink_udp_datagrams_failed')} failed counted",
      c.get("mavlink_udp_datagrams_failed", 0) > 0)
check("nobody listening: sent + failed is every frame",
      c.get("mavlink_udp_datagrams_sent", 0) + c.get("mavlink_udp_datagrams_failed", 0) == len(datagrams))

checks.finish(f"{len(datagrams)} datagrams decoded, {dict(sorted(seen.items()))},"
              f" {len(potentials)} sets of potentials")
