#!/usr/bin/env bash
# The smoke campaign end to end: `lgmd-rig campaign PLAN -j 2` writes
# summary.json and a junit.xml that Python's XML parser accepts (one
# testcase per trial, failures as the summary counts them), and the plan run
# as two shards, merged, gives byte for byte the same summary.
# usage: campaign_smoke.sh LGMD_RIG PLAN WORKDIR
set -euo pipefail
rig=$1 plan=$2 work=$3
rm -rf "$work"
"$rig" campaign "$plan" -j 2 --out "$work/whole"
"$rig" campaign "$plan" -j 1 --shard 1/2 --out "$work/shard1"
"$rig" campaign "$plan" -j 1 --shard 2/2 --out "$work/shard2"
"$rig" campaign merge "$work/shard1" "$work/shard2" --out "$work/merged"
python3 - "$work" <<'PY'
import json, sys, xml.etree.ElementTree as ET
work = sys.argv[1]
whole = json.load(open(f"{work}/whole/summary.json"))
suites = ET.parse(f"{work}/whole/junit.xml").getroot()
cases = suites.findall("./testsuite/testcase")
assert suites.tag == "testsuites", suites.tag
assert len(cases) == whole["trials_total"] == len(whole["results"]) > 0, (len(cases), whole["trials_total"])
failures = sum(1 for c in cases if c.find("failure") is not None)
errors = sum(1 for c in cases if c.find("error") is not None)
assert failures == whole["failed"] and errors == whole["errors"], (failures, errors, whole["failed"], whole["errors"])
assert [c.get("name") for c in cases] == [r["id"] for r in whole["results"]]
for r in whole["results"]:
    assert r["result"] in ("pass", "fail"), r  # every trial ran
    assert "telemetry_packets" in r["counters"], r
for k in (1, 2):
    shard = json.load(open(f"{work}/shard{k}/summary.json"))
    assert shard["shard"] == f"{k}/2" and shard["trials"] < whole["trials_total"], shard["shard"]
print(f"ok: {len(cases)} testcases, {whole['passed']} passed, {failures} failed")
PY
cmp "$work/whole/summary.json" "$work/merged/summary.json"
echo "ok: two shards merged give the single run's summary.json byte for byte"
