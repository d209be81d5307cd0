// Page state shared by the panels: the messages held (what window.passidView exposes).

export const MAX_ROWS = 20000; // series rows held (the charts show the last WINDOW_S of them)
export const MAX_EVENTS = 5000;
export const MAX_VERDICTS = 500;

export const store = {
  connected: false,
  hello: null,
  model: null,
  poses: 0,
  lastPose: null,
  rows: [],
  events: [],
  params: {}, // component -> name -> last param message
  verdicts: [],
  replay: null,
  resets: 0,
  status: null,
  simTime: null,
};

// Appends rows in time order; a row earlier than the newest held one starts a new run: the held
// rows are dropped (uPlot needs increasing x). Returns true when rows were dropped that way.
export function appendRows(rows) {
  const held = store.rows;
  let restarted = false;
  for (const row of rows) {
    if (!row || typeof row.t !== 'number') continue;
    if (held.length && row.t < held[held.length - 1].t) {
      held.length = 0;
      restarted = true;
    }
    held.push(row);
  }
  if (held.length > MAX_ROWS) held.splice(0, held.length - MAX_ROWS);
  if (held.length) noteTime(held[held.length - 1].t);
  return restarted;
}

export function appendEvent(ev) {
  store.events.push(ev);
  if (store.events.length > MAX_EVENTS) store.events.splice(0, store.events.length - MAX_EVENTS);
}

export function appendVerdict(v) {
  store.verdicts.push(v);
  if (store.verdicts.length > MAX_VERDICTS) store.verdicts.splice(0, store.verdicts.length - MAX_VERDICTS);
}

export function noteParam(msg) {
  const byName = store.params[msg.component] || (store.params[msg.component] = {});
  byName[msg.name] = msg;
}

export function noteTime(t) {
  if (typeof t === 'number' && Number.isFinite(t)) store.simTime = t;
}

// What a replay seek ("reset") and a new connection clear: charts, events, robot pose.
export function clearTimeline() {
  store.rows.length = 0;
  store.events.length = 0;
  store.lastPose = null;
  store.simTime = null;
}
