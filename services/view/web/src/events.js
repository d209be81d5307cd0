// Events timeline: the list of "event" messages, newest at the top.
import { throttledFrame } from './frame.js';

const MAX_ITEMS = 1000;

function severity(kind) {
  if (kind === 'fell' || kind === 'contact_lost' || kind === 'body_removed') return 'ev-bad';
  if (kind === 'damping_on' || kind === 'damping_off') return 'ev-warn';
  if (kind === 'armed' || kind === 'disarmed') return 'ev-ok';
  if (typeof kind === 'string' && (kind.includes('ramp') || kind.includes('param') || kind.includes('gain'))) return 'ev-gain';
  return '';
}

function item(ev) {
  const li = document.createElement('li');
  const cls = severity(ev.kind);
  if (cls) li.className = cls;
  li.dataset.kind = ev.kind == null ? '' : String(ev.kind);
  const cells = [
    ['ev-t', typeof ev.t === 'number' ? ev.t.toFixed(3) : '-'],
    ['ev-source', ev.source ?? ''],
    ['ev-kind', ev.kind ?? ''],
    ['ev-text', ev.text ?? ''],
  ];
  for (const [c, text] of cells) {
    const span = document.createElement('span');
    span.className = c;
    span.textContent = String(text);
    span.title = String(text);
    li.appendChild(span);
  }
  if (typeof ev.value === 'number') li.title = `value ${ev.value}`;
  return li;
}

export function createEvents(list) {
  let queue = [];

  function flush() {
    if (!queue.length) return;
    const frag = document.createDocumentFragment();
    for (let i = queue.length - 1; i >= 0; i--) frag.appendChild(item(queue[i]));
    queue = [];
    list.insertBefore(frag, list.firstChild);
    while (list.childElementCount > MAX_ITEMS) list.lastElementChild.remove();
  }

  const scheduleFlush = throttledFrame(flush);

  return {
    add(ev) {
      queue.push(ev);
      if (queue.length > MAX_ITEMS) queue.splice(0, queue.length - MAX_ITEMS);
      scheduleFlush();
    },
    clear() {
      queue = [];
      list.replaceChildren();
    },
  };
}
