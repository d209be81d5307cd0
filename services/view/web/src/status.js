// Status line: connection, mode, source, dropped frames, server text, sim time.

import { throttledFrame } from './frame.js';

export function createStatus() {
  const el = (id) => document.getElementById(id);
  const conn = el('status-conn');
  const mode = el('status-mode');
  const source = el('status-source');
  const time = el('status-time');
  const dropped = el('status-dropped');
  const text = el('status-text');
  let pendingTime = null;
  const showTime = throttledFrame(() => {
    time.textContent = typeof pendingTime === 'number' ? `t = ${pendingTime.toFixed(2)} s` : 't = -';
  });

  return {
    setConnected(on) {
      conn.textContent = on ? 'connected' : 'disconnected';
      conn.className = `pill ${on ? 'pill-on' : 'pill-off'}`;
    },
    setHello(hello) {
      mode.textContent = hello && hello.mode ? hello.mode : '';
      source.textContent = hello && hello.source ? hello.source : '';
      source.title = source.textContent;
    },
    setStatus(msg) {
      if (typeof msg.text === 'string') {
        text.textContent = msg.text;
        text.title = msg.text;
      }
      if ('dropped' in msg) {  // a status without it leaves the count as it was
        const n = Number(msg.dropped) || 0;
        dropped.textContent = `dropped ${n}`;
        dropped.classList.toggle('has-drops', n > 0);
      }
    },
    setTime(t) {
      pendingTime = t;
      showTime();
    },
  };
}
