// Drives the passid view page in headless Chromium (puppeteer-core) and prints one JSON verdict.
//
// node tests/browser/view_page.mjs --modules DIR --url http://127.0.0.1:PORT/ --check live|replay
//   [--timeout S] [--screenshot FILE] [--set-component C --set-name N --set-delta D]
//   [--seek T] [--wait-event KIND] [--quiet-s S] [--chromium PATH] [--viewport WxH]
// Every wait is bounded by --timeout (default 60 s, for the whole run); the browser is always closed.
import path from 'node:path';
import fs from 'node:fs';
import { createRequire } from 'node:module';

function parseArgs(argv) {
  const o = {
    modules: null, url: null, check: null, timeout: 60, screenshot: null,
    setComponent: 'controller', setName: null, setDelta: 0.5, seek: null,
    waitEvent: null, quietS: 1.0, chromium: '/usr/bin/chromium', viewport: '1600x900',
  };
  const keys = {
    '--modules': 'modules', '--url': 'url', '--check': 'check', '--timeout': 'timeout',
    '--screenshot': 'screenshot', '--set-component': 'setComponent', '--set-name': 'setName',
    '--set-delta': 'setDelta', '--seek': 'seek', '--wait-event': 'waitEvent', '--quiet-s': 'quietS',
    '--chromium': 'chromium', '--viewport': 'viewport',
  };
  const numeric = new Set(['timeout', 'setDelta', 'seek', 'quietS']);
  for (let i = 0; i < argv.length; i++) {
    const key = keys[argv[i]];
    if (!key || i + 1 >= argv.length) throw new Error(`bad argument ${argv[i]}`);
    const v = argv[++i];
    o[key] = numeric.has(key) ? Number(v) : v;
    if (numeric.has(key) && !Number.isFinite(o[key])) throw new Error(`${argv[i - 1]} needs a number`);
  }
  if (!o.modules || !o.url || !['live', 'replay'].includes(o.check)) {
    throw new Error('need --modules DIR --url URL --check live|replay');
  }
  if (o.check === 'replay' && o.seek === null) throw new Error('--check replay needs --seek T');
  return o;
}

const out = { ok: false };
let opts;
try {
  opts = parseArgs(process.argv.slice(2));
} catch (err) {
  process.stdout.write(`${JSON.stringify({ ok: false, error: err.message })}\n`);
  process.exit(1);
}

const deadline = Date.now() + opts.timeout * 1000;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const remainingMs = () => deadline - Date.now();

// Polls fn (in the page) until it returns a truthy value; throws "timeout: what" at the deadline.
async function waitFor(page, what, fn, ...args) {
  for (;;) {
    const v = await page.evaluate(fn, ...args);
    if (v) return v;
    if (remainingMs() <= 0) throw new Error(`timeout: ${what}`);
    await sleep(100);
  }
}

let browser = null;
// Hard stop: a hung CDP call must not outlive the timeout.
const killer = setTimeout(() => {
  out.ok = false;
  out.error = out.error || 'timeout: the driver hung';
  process.stdout.write(`${JSON.stringify(out)}\n`);
  try {
    if (browser && browser.process()) browser.process().kill('SIGKILL');
  } catch {}
  process.exit(1);
}, opts.timeout * 1000 + 15000);

const nextFrames = (page) =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

// Clicks selector; retries while the element is being replaced (the page re-renders tables).
async function clickRetry(page, selector) {
  for (let i = 0; ; i++) {
    try {
      await page.click(selector);
      return;
    } catch (err) {
      if (i >= 10 || remainingMs() <= 0) throw err;
      await sleep(100);
    }
  }
}

async function waitForFile(file) {
  while (!fs.existsSync(file)) {
    if (remainingMs() <= 0) throw new Error(`timeout: no ${file}`);
    await sleep(1000);
  }
}

async function pageSummary(page) {
  return page.evaluate(() => {
    const v = window.passidView;
    if (!v) return null;
    return {
      connected: v.connected, poses: v.poses, rows: v.rows.length, latest_row: v.latestRow(),
      hello: v.hello, hand_target: v.lastPose ? v.lastPose.hand_target : null,
      bodies: v.model && Array.isArray(v.model.bodies) ? v.model.bodies.map((b) => b.name) : null,
      events: v.events.map((e) => e.kind), resets: v.resets, replay: v.replay, verdicts: v.verdicts.length,
    };
  });
}

// Counts pixels of the 3D canvas inside robotScreenBox() that differ from the clear colour by
// more than 30 in some channel (the grid is drawn within 30 of the clear colour: never counted).
async function countRobotPixels(page) {
  const canvas = await page.$('#scene canvas');
  if (!canvas) throw new Error('no 3D canvas');
  const box = await page.evaluate(() => window.passidView.robotScreenBox());
  if (!box) throw new Error('robotScreenBox() is null');
  const png = await canvas.screenshot({ encoding: 'base64' });
  const counted = await page.evaluate(async (b64, b) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d', { willReadFrequently: true });
    ctx.drawImage(img, 0, 0);
    const el = document.querySelector('#scene canvas');
    const rect = el.getBoundingClientRect();
    const sx = img.width / rect.width;
    const sy = img.height / rect.height;
    const bg = (el.dataset.clearColor || '0,0,0').split(',').map(Number);
    const x0 = Math.max(0, Math.floor(b.x * sx));
    const y0 = Math.max(0, Math.floor(b.y * sy));
    const x1 = Math.min(img.width, Math.ceil((b.x + b.w) * sx));
    const y1 = Math.min(img.height, Math.ceil((b.y + b.h) * sy));
    if (x1 <= x0 || y1 <= y0) return { robot_pixels: 0, box_pixels: 0, background: bg };
    const d = ctx.getImageData(x0, y0, x1 - x0, y1 - y0).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - bg[0]) > 30 || Math.abs(d[i + 1] - bg[1]) > 30 || Math.abs(d[i + 2] - bg[2]) > 30) n++;
    }
    return { robot_pixels: n, box_pixels: (x1 - x0) * (y1 - y0), background: bg };
  }, png, box);
  return { robot_box: box, ...counted };
}

async function checkLive(page) {
  await waitFor(page, 'connected, model and a pose', () => {
    const v = window.passidView;
    return v && v.connected && v.model && v.poses >= 1;
  });
  const first = await page.evaluate(() => ({ links: window.passidView.model.links.length }));
  out.links = first.links;

  if (opts.setName) {
    const comp = opts.setComponent;
    const name = opts.setName;
    await waitFor(page, `parameter ${comp} ${name}`, (c, n) => {
      const p = window.passidView.params[c];
      return !!(p && p[n]);
    }, comp, name);
    // the real UI: component select, filter, click the row (fills the editor), edit, Set
    await waitFor(page, `component ${comp} in #gain-component`, (c) =>
      [...document.querySelectorAll('#gain-component option')].some((o) => o.value === c), comp);
    await page.select('#gain-component', comp);
    await page.click('#gain-filter', { clickCount: 3 });
    await page.type('#gain-filter', name);
    const rowSel = `#gain-table tr.g-row[data-name="${name.replace(/["\\]/g, '\\$&')}"]`;
    await waitFor(page, `row ${name} in the gains table`, (s) => !!document.querySelector(s), rowSel);
    await nextFrames(page);
    await clickRetry(page, rowSel);
    const before = await page.$eval('#gain-value', (e) => e.value);
    const nums = before.split(/[\s,;]+/).filter(Boolean).map(Number);
    if (!nums.length || !nums.every(Number.isFinite)) throw new Error(`${name} is not numeric: "${before}"`);
    const sent = nums.map((x) => Number((x + opts.setDelta).toPrecision(12)));
    await page.$eval('#gain-value', (e) => { e.value = ''; });
    await page.type('#gain-value', sent.join(', '));
    const nVerdicts = await page.evaluate(() => window.passidView.verdicts.length);
    out.set = { component: comp, name, value_before: nums, value_sent: sent, verdict: null };
    await page.click('#gain-set');
    const verdict = await waitFor(page, 'a verdict', (n) => {
      const v = window.passidView.verdicts;
      return v.length > n ? v[v.length - 1] : null;
    }, nVerdicts);
    out.set.verdict = verdict;
    out.set.verdict_text = await page.$eval('#gain-verdict', (e) => e.textContent);
  }

  if (opts.waitEvent) {
    out.event_found = false;
    await waitFor(page, `event ${opts.waitEvent} in the events list`, (k) =>
      [...document.querySelectorAll('#events-list li .ev-kind')].some((e) => e.textContent === k), opts.waitEvent);
    out.event_found = true;
  }

  if (opts.quietS > 0) {
    let last = null;
    let since = Date.now();
    for (;;) {
      const mark = await page.evaluate(() => {
        const r = window.passidView.latestRow();
        return `${window.passidView.rows.length}/${r ? r.seq : ''}/${r ? r.t : ''}`;
      });
      if (mark !== last) {
        last = mark;
        since = Date.now();
      } else if (Date.now() - since >= opts.quietS * 1000) break;
      if (remainingMs() <= 0) throw new Error(`timeout: rows never stopped for ${opts.quietS} s`);
      await sleep(100);
    }
  }
  await nextFrames(page); // the last pose and rows drawn

  if (opts.screenshot) await page.screenshot({ path: opts.screenshot, fullPage: false });
  Object.assign(out, await countRobotPixels(page));
  const s = await pageSummary(page);
  out.pose_count = s.poses;
  out.latest_row = s.latest_row;
  out.rows = s.rows;
  out.events = s.events;
  out.hello = s.hello;
  out.hand_target = s.hand_target;
  out.bodies = s.bodies;
  if (!(out.robot_pixels > 0)) throw new Error('no robot pixels in the robot box');
}

async function checkReplay(page) {
  const T = opts.seek;
  await waitFor(page, 'hello (replay) and the model', () => {
    const v = window.passidView;
    return v && v.connected && v.hello && v.hello.mode === 'replay' && v.model;
  });
  await waitFor(page, 'the replay controls', () => !document.getElementById('replay-controls').hidden);
  await page.click('#replay-pause');
  await waitFor(page, 'a paused replay message', () => {
    const r = window.passidView.replay;
    return r && r.playing === false;
  });
  const resets = await page.evaluate(() => window.passidView.resets);
  await page.$eval('#replay-seek-time', (e) => { e.value = ''; });
  await page.type('#replay-seek-time', String(T));
  await page.click('#replay-seek-go');
  await waitFor(page, 'a reset', (n) => window.passidView.resets > n, resets);
  await waitFor(page, `rows and a paused replay message at t >= ${T - 0.05}`, (t) => {
    const v = window.passidView;
    return v.rows.length > 0 && v.replay && v.replay.t >= t - 0.05 && v.replay.playing === false;
  }, T);
  // the history up to T may come in more than one message: wait until it settles (<= 2 s)
  let last = -1;
  for (let i = 0; i < 20 && remainingMs() > 0; i++) {
    const n = await page.evaluate(() => window.passidView.rows.length);
    if (n === last) break;
    last = n;
    await sleep(100);
  }
  if (opts.screenshot) await page.screenshot({ path: opts.screenshot, fullPage: false });
  const r = await page.evaluate((t) => {
    const v = window.passidView;
    let at = null;
    for (const row of v.rows) if (row.t <= t) at = row;
    return { row_at_seek: at, rows: v.rows.length, replay: v.replay, events: v.events.map((e) => e.kind), resets: v.resets,
      bodies: v.model && Array.isArray(v.model.bodies) ? v.model.bodies.map((b) => b.name) : null };
  }, T);
  Object.assign(out, r);
  if (!out.row_at_seek) throw new Error(`no row with t <= ${T}`);
}

async function main() {
  const require = createRequire(path.join(path.resolve(opts.modules), 'x.js'));
  const puppeteer = require('puppeteer-core');
  await waitForFile(opts.chromium);
  const [vw, vh] = opts.viewport.split('x').map(Number);
  browser = await puppeteer.launch({
    executablePath: opts.chromium,
    headless: true,
    args: ['--no-sandbox', '--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--ignore-gpu-blocklist', `--window-size=${vw},${vh}`],
    defaultViewport: { width: vw, height: vh, deviceScaleFactor: 1 },
    protocolTimeout: Math.max(10000, opts.timeout * 1000),
  });
  const page = await browser.newPage();
  const errors = [];
  out.errors = errors;
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.setDefaultTimeout(Math.max(1000, remainingMs()));
  await page.goto(opts.url, { waitUntil: 'load', timeout: Math.max(1000, remainingMs()) });
  out.webgl = await page.evaluate(() => {
    const c = document.querySelector('#scene canvas');
    const gl = c && (c.getContext('webgl2') || c.getContext('webgl'));
    if (!gl) return null;
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    return ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  });
  if (!out.webgl) throw new Error('no WebGL context in the page');
  if (opts.check === 'live') await checkLive(page);
  else await checkReplay(page);
  out.ok = true;
}

let code = 1;
try {
  await main();
  code = 0;
} catch (err) {
  out.ok = false;
  out.error = err && err.message ? err.message : String(err);
  try {
    const pages = browser ? await browser.pages() : [];
    const page = pages[pages.length - 1];
    if (page && !out.rows) {
      const s = await Promise.race([pageSummary(page), sleep(3000).then(() => null)]);
      if (s) out.had = s;
    }
  } catch {}
} finally {
  if (browser) {
    await Promise.race([browser.close().catch(() => {}), sleep(5000)]);
    try {
      if (browser.process() && browser.process().exitCode === null) browser.process().kill('SIGKILL');
    } catch {}
  }
  clearTimeout(killer);
}
process.stdout.write(`${JSON.stringify(out)}\n`);
process.exit(code);
