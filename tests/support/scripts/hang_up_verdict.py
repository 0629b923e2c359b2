#!/usr/bin/env python3
"""Checks a realtime trial that a device hanging up ended: verdict.json fails,
is not completed, and its firmware_failure says "hung up" and names each
NEEDLE (the firmware, the device path). Prints one ok or FAIL line.

usage: hang_up_verdict.py VERDICT.json NEEDLE...
"""
import json
import sys

v = json.load(open(sys.argv[1]))
f = v["firmware_failure"] or ""
p = []
if v["result"] != "fail":
    p.append("result " + v["result"])
if v["completed"] is not False:
    p.append("completed")
if "hung up" not in f or any(n not in f for n in sys.argv[2:]):
    p.append("firmware_failure does not name the hang-up and %s: %s" % (", ".join(sys.argv[2:]), f))
if p:
    print("FAIL: hang-up: " + "; ".join(p))
    sys.exit(1)
print("ok: hang-up: " + f)
