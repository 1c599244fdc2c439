// Interop test with the ecosystem's own rosbridge client: roslib (npm) against samuel-robotd.
// Run: SAMUEL_ROBOTD=build/dev/app/samuel-robotd node tests/robot/interop.test.js (run directly,
// not under `node --test`, so that its exit code 77 for a missing roslib reaches CTest as a skip)
'use strict';
const { test, before, after } = require('node:test');
const assert = require('node:assert');
const { spawn } = require('node:child_process');
const path = require('node:path');
let ROSLIB;
try {
  ROSLIB = require('roslib');
} catch (e) {
  console.log('roslib is not installed: npm ci --prefix tests/robot (skipped)');
  process.exit(77);
}

const robotd = process.env.SAMUEL_ROBOTD || path.join(__dirname, '../../build/dev/app/samuel-robotd');
const port = 9300 + (process.pid % 500);
const timeScale = 4; // simulated seconds per real second
let daemon;
let ros;

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
function call(name, type, args) {
  const s = new ROSLIB.Service({ ros, name, serviceType: type });
  return new Promise((resolve, reject) => s.callService(new ROSLIB.ServiceRequest(args), resolve, reject));
}

before(async () => {
  daemon = spawn(robotd, ['--port', String(port), '--time-scale', String(timeScale)], { stdio: ['ignore', 'ignore', 'pipe'] });
  // Wait for "listening" on stderr, at most 10 s.
  await new Promise((resolve, reject) => {
    const t = setTimeout(() => reject(new Error('samuel-robotd did not start')), 10000);
    daemon.stderr.on('data', (d) => { if (String(d).includes('listening')) { clearTimeout(t); resolve(); } });
    daemon.on('exit', (c) => reject(new Error('samuel-robotd exited with ' + c)));
  });
  ros = new ROSLIB.Ros({ url: `ws://127.0.0.1:${port}` });
  await new Promise((resolve, reject) => { ros.on('connection', resolve); ros.on('error', reject); });
});

after(() => {
  if (ros) ros.close();
  if (daemon) daemon.kill('SIGTERM');
});

test('a teleop client drives the base with no trial, and /odom comes at 10 Hz', async () => {
  let odom = null;
  let odomCount = 0;
  let sonarCount = 0;
  const odomTopic = new ROSLIB.Topic({ ros, name: '/odom', messageType: 'nav_msgs/Odometry' });
  const sonarTopic = new ROSLIB.Topic({ ros, name: '/sonar', messageType: 'sensor_msgs/LaserScan' });
  const onOdom = (m) => { odom = m; odomCount += 1; };
  const onSonar = () => { sonarCount += 1; };
  odomTopic.subscribe(onOdom);
  sonarTopic.subscribe(onSonar);
  const cmd = new ROSLIB.Topic({ ros, name: '/cmd_vel', messageType: 'geometry_msgs/Twist' });
  cmd.advertise();
  await sleep(500);
  assert.ok(odom, 'odometry arrives with no trial');
  const x0 = odom.pose.pose.position.x;
  odomCount = 0;
  sonarCount = 0;
  const drive = setInterval(() => cmd.publish(new ROSLIB.Message({ linear: { x: 0.1, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } })), 50);
  await sleep(1000); // 4 s simulated
  clearInterval(drive);
  const moved = odom.pose.pose.position.x - x0;
  assert.ok(moved > 0.2 && moved < 0.6, 'moved about 4 s x 0.1 m/s without a trial: ' + moved);
  // 4 simulated seconds: 40 odometry messages at 10 Hz, 4 sonar rings at the decision rate.
  assert.ok(odomCount >= 34 && odomCount <= 46, '/odom at 10 Hz: ' + odomCount + ' in 4 s');
  assert.ok(sonarCount >= 3 && sonarCount <= 5, '/sonar once a decision: ' + sonarCount);
  assert.ok(odom.header && odom.header.stamp && typeof odom.header.stamp.sec === 'number', 'stamped');
  await sleep(600); // the watchdog
  assert.strictEqual(odom.twist.twist.linear.x, 0, 'wheels stopped by the watchdog');
  odomTopic.unsubscribe(onOdom);
  sonarTopic.unsubscribe(onSonar);
});

test('odometry moves under /cmd_vel, stops by the watchdog, and commands are clamped', async () => {
  const started = await call('/samuel/start_trial', 'samuel/StartTrial', { layout_seed: 12345 });
  assert.strictEqual(started.layout_seed, 12345);
  let odom = null;
  let sonar = null;
  new ROSLIB.Topic({ ros, name: '/odom', messageType: 'nav_msgs/Odometry' }).subscribe((m) => { odom = m; });
  new ROSLIB.Topic({ ros, name: '/sonar', messageType: 'sensor_msgs/LaserScan' }).subscribe((m) => { sonar = m; });
  const cmd = new ROSLIB.Topic({ ros, name: '/cmd_vel', messageType: 'geometry_msgs/Twist' });
  cmd.advertise();
  await sleep(600);
  assert.ok(odom, 'odometry arrives');
  assert.ok(sonar && sonar.ranges.length === 16, 'the sonar ring has 16 ranges');
  const x0 = odom.pose.pose.position.x;
  // 5 m/s asked: the base clamps it to the task's 5 in/s (0.127 m/s). 50 ms real = 0.2 s simulated.
  const drive = setInterval(() => cmd.publish(new ROSLIB.Message({ linear: { x: 5.0, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } })), 50);
  await sleep(1500); // 6 s simulated
  assert.ok(odom.twist.twist.linear.x <= 0.127 + 1e-9, 'speed clamped to the limit: ' + odom.twist.twist.linear.x);
  const moved = odom.pose.pose.position.x - x0;
  assert.ok(moved > 0.3 && moved < 0.9, 'moved about 6 s x 0.127 m/s: ' + moved);
  clearInterval(drive);
  // The watchdog: no command for 0.5 s simulated stops the wheels.
  await sleep(600);
  const xStop = odom.pose.pose.position.x;
  assert.strictEqual(odom.twist.twist.linear.x, 0, 'wheels stopped');
  await sleep(600);
  assert.strictEqual(odom.pose.pose.position.x, xStop, 'no motion after the watchdog');
  // The e-stop latches: commands are ignored until it is cleared.
  new ROSLIB.Topic({ ros, name: '/estop', messageType: 'std_msgs/Bool' }).publish(new ROSLIB.Message({ data: true }));
  const push = setInterval(() => cmd.publish(new ROSLIB.Message({ linear: { x: 0.1, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } })), 50);
  await sleep(800);
  assert.strictEqual(odom.pose.pose.position.x, xStop, 'no motion under the e-stop');
  await call('/samuel/clear_estop', 'std_srvs/Trigger', {});
  await sleep(800);
  clearInterval(push);
  assert.ok(odom.pose.pose.position.x > xStop, 'moves again once cleared');
  const status = await call('/samuel/trial_status', 'samuel/TrialStatus', {});
  assert.ok(['running', 'success', 'collision', 'timeout'].includes(status.outcome));
});

test('with a secret, an unauthenticated client reads nothing and moves nothing', async () => {
  const crypto = require('node:crypto');
  const secret = 'bench-secret';
  const p2 = port + 1;
  const guarded = spawn(robotd, ['--port', String(p2), '--time-scale', String(timeScale), '--secret', secret], { stdio: ['ignore', 'ignore', 'pipe'] });
  try {
    await new Promise((resolve, reject) => {
      const t = setTimeout(() => reject(new Error('no start')), 10000);
      guarded.stderr.on('data', (d) => { if (String(d).includes('listening')) { clearTimeout(t); resolve(); } });
    });
    const connect = () => new Promise((resolve, reject) => {
      const r = new ROSLIB.Ros({ url: `ws://127.0.0.1:${p2}` });
      r.on('connection', () => resolve(r));
      r.on('error', reject);
    });
    // The authenticated observer: the rosauth MAC over the secret.
    const owner = await connect();
    const t = Math.floor(Date.now() / 1000);
    const end = t + 600;
    const mac = crypto.createHash('sha512').update(secret + 'owner' + 'robot' + 'r4nd' + t + 'admin' + end).digest('hex');
    owner.authenticate(mac, 'owner', 'robot', 'r4nd', t, 'admin', end);
    await sleep(200);
    const s = new ROSLIB.Service({ ros: owner, name: '/samuel/start_trial', serviceType: 'samuel/StartTrial' });
    await new Promise((resolve, reject) => s.callService(new ROSLIB.ServiceRequest({ layout_seed: 12345 }), resolve, reject));
    let odom = null;
    new ROSLIB.Topic({ ros: owner, name: '/odom', messageType: 'nav_msgs/Odometry' }).subscribe((m) => { odom = m; });
    await sleep(600);
    assert.ok(odom, 'the authenticated client reads the odometry');
    const x0 = odom.pose.pose.position.x;
    // The stranger: no auth. It hears nothing and its commands move nothing.
    const stranger = await connect();
    let heard = 0;
    new ROSLIB.Topic({ ros: stranger, name: '/odom', messageType: 'nav_msgs/Odometry' }).subscribe(() => { heard++; });
    const cmd = new ROSLIB.Topic({ ros: stranger, name: '/cmd_vel', messageType: 'geometry_msgs/Twist' });
    const push = setInterval(() => cmd.publish(new ROSLIB.Message({ linear: { x: 0.1, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } })), 50);
    await sleep(1000);
    clearInterval(push);
    assert.strictEqual(heard, 0, 'the stranger read nothing');
    assert.strictEqual(odom.pose.pose.position.x, x0, 'the stranger moved nothing');
    stranger.close();
    // A recorded auth frame, replayed, is refused: its nonce was used.
    const replayer = await connect();
    replayer.authenticate(mac, 'owner', 'robot', 'r4nd', t, 'admin', end);
    let replayed = 0;
    new ROSLIB.Topic({ ros: replayer, name: '/odom', messageType: 'nav_msgs/Odometry' }).subscribe(() => { replayed++; });
    await sleep(800);
    assert.strictEqual(replayed, 0, 'a replayed auth reads nothing');
    replayer.close();
    owner.close();
  } finally {
    guarded.kill('SIGTERM');
  }
});
