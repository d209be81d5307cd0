// WebSocket to the passid view server: JSON text frames in and out, reconnect with backoff.

const FIRST_DELAY_MS = 500;
const MAX_DELAY_MS = 5000;

// connect({url, onMessage(msg), onOpen(), onClose()}) -> {send(obj) -> bool, connected}
export function connect({ url, onMessage, onOpen, onClose }) {
  let ws = null;
  let delay = FIRST_DELAY_MS;
  let timer = null;

  function schedule() {
    if (timer !== null) return;
    timer = setTimeout(open, delay);
    delay = Math.min(delay * 2, MAX_DELAY_MS);
  }

  function open() {
    timer = null;
    let sock;
    try {
      sock = new WebSocket(url);
    } catch (err) {
      console.warn('passid view: cannot open', url, err);
      schedule();
      return;
    }
    ws = sock;
    sock.onopen = () => {
      delay = FIRST_DELAY_MS;
      if (onOpen) onOpen();
    };
    sock.onmessage = (ev) => {
      if (typeof ev.data !== 'string') return;
      let msg;
      try {
        msg = JSON.parse(ev.data);
      } catch (err) {
        console.warn('passid view: frame is not JSON:', String(ev.data).slice(0, 80));
        return;
      }
      if (!msg || typeof msg.type !== 'string') return;
      try {
        onMessage(msg);
      } catch (err) {
        console.error(`passid view: handling a "${msg.type}" message failed:`, err);
      }
    };
    sock.onerror = () => {}; // a close event follows
    sock.onclose = () => {
      if (ws === sock) ws = null;
      if (onClose) onClose();
      schedule();
    };
  }

  open();
  return {
    send(obj) {
      if (!ws || ws.readyState !== WebSocket.OPEN) return false;
      ws.send(JSON.stringify(obj));
      return true;
    },
    get connected() {
      return !!ws && ws.readyState === WebSocket.OPEN;
    },
  };
}
