// Decodes the rig's MAVLink stream with an independent library (node-mavlink
// from the npm registry) and compares every field with the values
// mavlink_sample.cpp sends, converted to NED / FRD here by the rule in
// rig/telemetry_out/enu_to_ned.hpp.
//
//   node mavlink_decode_test.cjs NODE_MODULES_DIR MAVLINK_SAMPLE_EXE
// (mavlink_decode_test.sh installs node-mavlink first)
// Exit 0 when every check passes; 1 with each failure listed.
'use strict';
const path = require('path');
const dgram = require('dgram');
const { spawn } = require('child_process');
const [modules, sample] = process.argv.slice(2);
const { MavLinkPacketSplitter, MavLinkPacketParser, minimal, common } = require(path.resolve(modules, 'node-mavlink'));

const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };
const failures = [];
const check = (what, ok) => { if (!ok) failures.push(what); };
const near = (what, got, want, tol) =>
  check(`${what}: got ${got}, want ${want} +- ${tol}`, got > want - tol && got < want + tol);
const equal = (what, got, want) => check(`${what}: got ${got}, want ${want}`, got === want);

const cdeg = (v) => (v * Math.PI) / 18000;
const wrap = (a) => { let r = a - 2 * Math.PI * Math.round(a / (2 * Math.PI)); return r <= -Math.PI ? r + 2 * Math.PI : r; };

let crcErrors = 0;
const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => { crcErrors++; } });
const parser = splitter.pipe(new MavLinkPacketParser());
const packets = [];
parser.on('data', (p) => packets.push(p));

const sock = dgram.createSocket('udp4');
sock.on('message', (msg) => splitter.write(msg));
sock.bind(0, '127.0.0.1', () => {
  const port = sock.address().port;
  const child = spawn(sample, [String(port)], { stdio: ['ignore', 'inherit', 'inherit'] });
  child.on('exit', (code) => {
    equal('mavlink_sample exit status', code, 0);
    setTimeout(() => { sock.close(); splitter.end(); setTimeout(finish, 100); }, 300);
  });
});

function finish() {
  equal('CRC errors (wrong CRC_EXTRA or layout)', crcErrors, 0);
  const decoded = packets.map((p) => ({ p, d: p.protocol.data(p.payload, REGISTRY[p.header.msgid]) }));
  const names = decoded.map(({ p }) => p.header.msgid).join(',');
  // status -> HEARTBEAT, SYS_STATUS; attitude; position; lgmd -> 4 x NAMED_VALUE_FLOAT; status again.
  equal('message ids in order', names, '0,1,30,32,251,251,251,251,0,1');
  decoded.forEach(({ p }, i) => {
    equal(`packet ${i} magic (v2)`, p.header.magic, 0xfd);
    equal(`packet ${i} seq`, p.header.seq, i);
    equal(`packet ${i} sysid`, p.header.sysid, 1);
    equal(`packet ${i} compid`, p.header.compid, 1);
  });
  if (decoded.length !== 10) return done();
  // v2 truncation: trailing zero bytes are not sent ("lgmd_u" leaves 4 of
  // the 10 name bytes zero; NAMED_VALUE_FLOAT's payload is 18 bytes).
  equal('NAMED_VALUE_FLOAT lgmd_u payload length (truncated)', decoded[4].p.header.payloadLength, 14);
  equal('ATTITUDE payload length (nothing to truncate)', decoded[2].p.header.payloadLength, 28);
  const [hb, sys, att, pos, u, d, l, r, hb2, sys2] = decoded.map((x) => x.d);
  equal('HEARTBEAT type', hb.type, 2);
  equal('HEARTBEAT autopilot', hb.autopilot, 0);
  equal('HEARTBEAT base_mode (custom | armed)', hb.baseMode, 1 | 128);
  equal('HEARTBEAT custom_mode (hover)', hb.customMode, 2);
  equal('HEARTBEAT system_status (active)', hb.systemStatus, 4);
  equal('HEARTBEAT mavlink_version', hb.mavlinkVersion, 3);
  equal('SYS_STATUS voltage_battery', sys.voltageBattery, 11100);
  equal('SYS_STATUS load (1500 of 2000 us)', sys.load, 750);
  equal('SYS_STATUS current_battery', sys.currentBattery, -1);
  equal('SYS_STATUS battery_remaining', sys.batteryRemaining, -1);
  equal('SYS_STATUS errors_comm before faults', sys.errorsComm, 0);
  // attitude sent: roll 1500, pitch -2200, yaw 3000 cdeg; rates 100, -200, 4500 cdeg/s (ENU / FLU)
  const tol = 1e-5;
  equal('ATTITUDE time_boot_ms', att.timeBootMs, 1240);
  near('ATTITUDE roll', att.roll, cdeg(1500), tol);
  near('ATTITUDE pitch', att.pitch, -cdeg(-2200), tol);
  near('ATTITUDE yaw', att.yaw, wrap(Math.PI / 2 - cdeg(3000)), tol);
  near('ATTITUDE rollspeed', att.rollspeed, cdeg(100), tol);
  near('ATTITUDE pitchspeed', att.pitchspeed, -cdeg(-200), tol);
  near('ATTITUDE yawspeed', att.yawspeed, -cdeg(4500), tol);
  // position sent: x 1500, y -250, z 1200 mm; v 300, -40, 10 mm/s (ENU)
  equal('LOCAL_POSITION_NED time_boot_ms', pos.timeBootMs, 1250);
  near('LOCAL_POSITION_NED x (north)', pos.x, -0.25, tol);
  near('LOCAL_POSITION_NED y (east)', pos.y, 1.5, tol);
  near('LOCAL_POSITION_NED z (down)', pos.z, -1.2, tol);
  near('LOCAL_POSITION_NED vx', pos.vx, -0.04, tol);
  near('LOCAL_POSITION_NED vy', pos.vy, 0.3, tol);
  near('LOCAL_POSITION_NED vz', pos.vz, -0.01, tol);
  const want = [['lgmd_u', 12.5], ['lgmd_d', 0.0], ['lgmd_l', 180.25], ['lgmd_r', -1.0]];
  [u, d, l, r].forEach((v, i) => {
    equal(`NAMED_VALUE_FLOAT ${i} name`, v.name.replace(/\0+$/, ''), want[i][0]);
    near(`NAMED_VALUE_FLOAT ${want[i][0]} value`, v.value, want[i][1], 1e-6);
    equal(`NAMED_VALUE_FLOAT ${want[i][0]} time_boot_ms`, v.timeBootMs, 1260);
  });
  equal('second HEARTBEAT base_mode (disarmed)', hb2.baseMode, 1);
  equal('second HEARTBEAT custom_mode (failsafe)', hb2.customMode, 6);
  equal('second HEARTBEAT system_status (critical)', hb2.systemStatus, 5);
  equal('second SYS_STATUS errors_comm (3 crc + 4 framing)', sys2.errorsComm, 7);
  equal('second SYS_STATUS voltage_battery', sys2.voltageBattery, 10500);
  done();
}

function done() {
  for (const f of failures) console.log('FAIL: ' + f);
  console.log(`${packets.length} packets decoded by node-mavlink, ${failures.length} failures`);
  process.exit(failures.length === 0 && packets.length > 0 ? 0 : 1);
}
