// A whole trial's live MAVLink (lgmd-rig run --mavlink-udp PORT) decoded by
// an independent library, node-mavlink: no CRC error, every datagram a
// packet, the five messages and the four C-LGMD potentials there, and
// verdict.json counting every datagram as sent.
//
//   node mavlink_trial_decode_test.cjs NODE_MODULES_DIR LGMD_RIG WORKDIR
// (mavlink_decode_test.sh installs node-mavlink first)
// Exit 0 when every check passes; 1 with each failure listed.
'use strict';
const fs = require('fs');
const path = require('path');
const dgram = require('dgram');
const { spawn } = require('child_process');
const [modules, rig, work] = process.argv.slice(2);
const { MavLinkPacketSplitter, MavLinkPacketParser, minimal, common } = require(path.resolve(modules, 'node-mavlink'));

const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };
const failures = [];
const check = (what, ok) => { if (!ok) failures.push(what); };

fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const scenario = path.join(work, 'hover.yaml');
fs.writeFileSync(scenario, 'name: mavlink-node\nduration_s: 3\n' +
                 'mission: {kind: hover, start_m: [-2, 0, 0], altitude_m: 1.0}\n');
const out = path.join(work, 'out');

let crcErrors = 0;
let datagrams = 0;
const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => { crcErrors++; } });
const parser = splitter.pipe(new MavLinkPacketParser());
const packets = [];
parser.on('data', (p) => packets.push(p));

const sock = dgram.createSocket({ type: 'udp4', recvBufferSize: 1 << 22 });
sock.on('message', (msg) => { datagrams++; splitter.write(msg); });
sock.bind(0, '127.0.0.1', () => {
  const port = sock.address().port;
  const child = spawn(rig, ['run', scenario, '--duration-s', '3', '--save-camera-every', '0', '--out', out,
                            '--mavlink-udp', String(port)], { stdio: ['ignore', 'inherit', 'inherit'] });
  child.on('exit', (code) => {
    check(`lgmd-rig run exit status ${code}`, code === 0);
    setTimeout(() => { sock.close(); splitter.end(); setTimeout(finish, 100); }, 300);
  });
});

function finish() {
  check(`CRC errors: ${crcErrors}`, crcErrors === 0);
  check(`${packets.length} packets from ${datagrams} datagrams`, packets.length === datagrams && datagrams > 100);
  const verdict = JSON.parse(fs.readFileSync(path.join(out, 'verdict.json'), 'utf8'));
  check(`verdict counts ${verdict.counters.mavlink_udp_datagrams_sent} sent, ${datagrams} received`,
        verdict.counters.mavlink_udp_datagrams_sent === datagrams);
  const ids = new Set();
  const names = new Set();
  for (const p of packets) {
    ids.add(p.header.msgid);
    check(`packet magic ${p.header.magic}`, p.header.magic === 0xfd);
    const d = p.protocol.data(p.payload, REGISTRY[p.header.msgid]);
    if (p.header.msgid === 251) names.add(d.name.replace(/\0+$/, ''));
    if (p.header.msgid === 0) check(`HEARTBEAT type ${d.type}`, d.type === 2);
  }
  for (const id of [0, 1, 30, 32, 251]) check(`message ${id} never received`, ids.has(id));
  for (const n of ['lgmd_u', 'lgmd_d', 'lgmd_l', 'lgmd_r']) check(`NAMED_VALUE_FLOAT ${n} never received`, names.has(n));
  for (const f of failures) console.log('FAIL: ' + f);
  console.log(`${packets.length} packets decoded by node-mavlink (ids ${[...ids].join(',')}), ${failures.length} failures`);
  process.exit(failures.length === 0 ? 0 : 1);
}
