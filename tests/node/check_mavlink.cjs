#!/usr/bin/env node
// Decodes divercontrolsink's MAVLink datagrams with node-mavlink, an implementation
// independent of ours (its own CRC, CRC_EXTRA table and message classes), and checks them
// against the JSON lines the element wrote for the same buffers.
// Usage: node check_mavlink.cjs MAVLINK_CAPTURE_EXECUTABLE   (exit 77: skipped)
'use strict';

let mavlink;
try {
  mavlink = require('node-mavlink');
} catch (e) {
  console.log('node-mavlink is not installed (scripts/install-deps.sh runs npm ci in tests/node): ' +
              e.message);
  process.exit(77);
}
const { MavLinkPacketSplitter, MavLinkPacketParser, minimal, common } = mavlink;
const dgram = require('dgram');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { spawn } = require('child_process');

const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };
const SYSTEM_ID = 255, COMPONENT_ID = 190, TARGET = 1, BUFFERS = 20;

function fail(message) {
  console.error('check_mavlink: FAIL: ' + message);
  process.exit(1);
}

function expect(cond, message) {
  if (!cond) fail(message);
}

// C's lround: half away from zero.
function lround(v) { return Math.sign(v) * Math.round(Math.abs(v)); }

const helper = process.argv[2];
expect(helper, 'usage: check_mavlink.cjs MAVLINK_CAPTURE');
const datagrams = [];
const socket = dgram.createSocket('udp4');
socket.on('message', (msg) => datagrams.push(Buffer.from(msg)));
socket.bind(0, '127.0.0.1', () => {
  const port = socket.address().port;
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'divercontrol-mavlink-'));
  const jsonPath = path.join(dir, 'track.jsonl');
  const child = spawn(helper, [String(port), jsonPath], { stdio: 'inherit' });
  child.on('exit', (code) => {
    expect(code === 0, `${helper} exited with ${code}`);
    setTimeout(() => {
      socket.close();
      decode(jsonPath);
      fs.rmSync(dir, { recursive: true, force: true });
    }, 300);
  });
});

function decode(jsonPath) {
  const records = fs.readFileSync(jsonPath, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  expect(records.length >= BUFFERS, `${records.length} JSON lines`);
  const splitter = new MavLinkPacketSplitter();
  const parser = splitter.pipe(new MavLinkPacketParser());
  const packets = [];
  parser.on('data', (p) => packets.push(p));
  parser.on('end', () => verify(splitter, packets, records));
  for (const d of datagrams) splitter.write(d);
  splitter.end();
}

function verify(splitter, packets, records) {
  expect(datagrams.length > BUFFERS, `only ${datagrams.length} datagrams`);
  expect(splitter.invalidPackages === 0, `${splitter.invalidPackages} packets failed the CRC`);
  expect(splitter.validPackages === datagrams.length,
         `${splitter.validPackages} valid packets in ${datagrams.length} datagrams`);
  expect(packets.length === datagrams.length,
         `${packets.length} packets in ${datagrams.length} datagrams`);

  const manual = [];
  let heartbeats = 0;
  packets.forEach((p, i) => {
    const h = p.header;
    expect(h.magic === 0xfd, 'not MAVLink v2');
    expect(h.sysid === SYSTEM_ID && h.compid === COMPONENT_ID, `ids ${h.sysid}/${h.compid}`);
    expect(h.incompatibilityFlags === 0, 'signed or unknown incompat flags');
    if (i > 0) {
      const prev = packets[i - 1].header.seq;
      expect(h.seq === ((prev + 1) & 0xff), `sequence ${prev} -> ${h.seq}`);
    }
    const clazz = REGISTRY[h.msgid];
    expect(clazz, `msgid ${h.msgid}`);
    const data = p.protocol.data(p.payload, clazz);
    if (h.msgid === common.ManualControl.MSG_ID) {
      manual.push(data);
    } else {
      expect(h.msgid === minimal.Heartbeat.MSG_ID, `unexpected msgid ${h.msgid}`);
      expect(data.type === minimal.MavType.GCS, `heartbeat type ${data.type}`);
      expect(data.autopilot === minimal.MavAutopilot.INVALID, `autopilot ${data.autopilot}`);
      expect(data.systemStatus === minimal.MavState.ACTIVE, `status ${data.systemStatus}`);
      expect(data.mavlinkVersion === 3, `mavlink_version ${data.mavlinkVersion}`);
      heartbeats++;
    }
  });
  expect(heartbeats >= 1, 'no HEARTBEAT');
  expect(manual.length > BUFFERS + 3, `${manual.length} MANUAL_CONTROL (failsafe not repeated?)`);

  let moving = 0;
  manual.forEach((m, i) => {
    expect(m.target === TARGET, `target ${m.target}`);
    expect(m.y === 0 && m.buttons === 0, 'lateral or buttons set');
    if (i < BUFFERS) {
      const c = records[i].command;
      const want = c.valid
          ? { x: lround(c.surge * 1000), z: lround(500 + c.pitch * 500), r: lround(c.yaw * 1000) }
          : { x: 0, z: 500, r: 0 };
      expect(m.x === want.x && m.z === want.z && m.r === want.r,
             `buffer ${i}: x,z,r ${m.x},${m.z},${m.r}, JSON says ${JSON.stringify(c)}`);
      if (c.valid && (m.x !== 0 || m.r !== 0 || m.z !== 500)) moving++;
      if (i >= 15) expect(!c.valid, `buffer ${i}: lost track but valid`);
    } else {
      expect(m.x === 0 && m.z === 500 && m.r === 0, `failsafe command ${i} not neutral`);
    }
  });
  expect(moving >= 10, `only ${moving} non-neutral commands`);
  const timeoutLine = records.find((r) => r.failsafe === 'timeout');
  expect(timeoutLine && timeoutLine.command.valid === false, 'no failsafe line in the JSON');
  console.log(`check_mavlink: ${packets.length} packets OK (${manual.length} MANUAL_CONTROL, ` +
              `${heartbeats} HEARTBEAT), decoded by node-mavlink`);
}
