// Entry point: connects to ws://<host>/ws and routes each message to the store and the panels.
import { connect } from './connection.js';
import { store, appendRows, appendEvent, appendVerdict, noteParam, noteTime, clearTimeline } from './store.js';
import { createScene } from './scene.js';
import { createCharts } from './charts.js';
import { createEvents } from './events.js';
import { createGains } from './gains.js';
import { createReplay } from './replay.js';
import { createStatus } from './status.js';
import { installHook } from './hook.js';
import { throttledFrame } from './frame.js';

function start() {
  const status = createStatus();
  const scene = createScene(document.getElementById('scene'));
  const charts = createCharts(document.getElementById('charts'), () => store.rows, () => store.events);
  const events = createEvents(document.getElementById('events-list'));
  const badgeFallen = document.getElementById('badge-fallen');
  const badgeDamping = document.getElementById('badge-damping');
  const sceneInfo = document.getElementById('scene-info');
  let poseTime = null;
  const showPoseTime = throttledFrame(() => {
    sceneInfo.textContent = typeof poseTime === 'number' ? `pose t = ${poseTime.toFixed(2)} s` : '';
  });
  let conn = null;
  const send = (obj) => (conn ? conn.send(obj) : false);
  const gains = createGains(send);
  const replay = createReplay(send);
  installHook(scene);

  function clearAll() {
    clearTimeline();
    events.clear();
    scene.clearPose();
    charts.markDirty();
    badgeFallen.hidden = true;
    badgeDamping.hidden = true;
    sceneInfo.textContent = '';
    status.setTime(null);
  }

  const handlers = {
    hello(msg) {
      // the server re-sends the model, parameters, events and series history after hello
      store.hello = msg;
      clearAll();
      status.setHello(msg);
      replay.setHello(msg);
    },
    model(msg) {
      store.model = msg;
      scene.setModel(msg);
    },
    pose(msg) {
      store.poses += 1;
      store.lastPose = msg;
      scene.applyPose(msg);
      badgeFallen.hidden = msg.fallen !== true;
      badgeDamping.hidden = msg.damping !== true;
      if (typeof msg.t === 'number') {
        poseTime = msg.t;
        showPoseTime();
        if (!store.rows.length) {
          noteTime(msg.t);
          status.setTime(store.simTime);
        }
      }
    },
    series(msg) {
      if (!Array.isArray(msg.rows) || !msg.rows.length) return;
      appendRows(msg.rows);
      charts.markDirty();
      status.setTime(store.simTime);
    },
    event(msg) {
      appendEvent(msg);
      events.add(msg);
      charts.markDirty();
    },
    param(msg) {
      if (typeof msg.component !== 'string' || typeof msg.name !== 'string') return;
      noteParam(msg);
      gains.onParam(msg);
    },
    verdict(msg) {
      appendVerdict(msg);
      gains.onVerdict(msg);
    },
    replay(msg) {
      store.replay = msg;
      replay.update(msg);
    },
    reset() {
      store.resets += 1;
      store.replay = null; // the next replay message tells the new time
      clearAll();
    },
    status(msg) {
      store.status = msg;
      status.setStatus(msg);
    },
  };

  const scheme = location.protocol === 'https:' ? 'wss' : 'ws';
  conn = connect({
    url: `${scheme}://${location.host}/ws`,
    onOpen() {
      store.connected = true;
      status.setConnected(true);
    },
    onClose() {
      store.connected = false;
      status.setConnected(false);
    },
    onMessage(msg) {
      const h = handlers[msg.type];
      if (h) h(msg);
    },
  });
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
