// All of the page's redraws in one animation frame, at most every PERIOD_MS: each frame costs a
// composite of the whole page (in software WebGL a large one), so updates that come at their own
// rates (poses, rows, the clock, events) share frames instead of adding them up.
const PERIOD_MS = 50;
const pending = new Set();
let timer = null;
let last = -Infinity;

function run(now) {
  timer = null;
  last = now;
  const fns = [...pending];
  pending.clear();
  for (const fn of fns) fn();
}

/// Runs fn (once, however often asked) in the next shared frame.
export function requestFrame(fn) {
  pending.add(fn);
  if (timer !== null) return;
  const wait = Math.max(0, last + PERIOD_MS - performance.now());
  timer = setTimeout(() => requestAnimationFrame(run), wait);
}

/// A function that asks for fn in the next shared frame.
export function throttledFrame(fn) {
  return () => requestFrame(fn);
}
