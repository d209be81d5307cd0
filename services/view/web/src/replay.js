// Replay controls (replay mode only): play, pause, seek slider and box, speed, time.

export function createReplay(send) {
  const el = (id) => document.getElementById(id);
  const box = el('replay-controls');
  const play = el('replay-play');
  const pause = el('replay-pause');
  const slider = el('replay-slider');
  const seekTime = el('replay-seek-time');
  const seekGo = el('replay-seek-go');
  const speed = el('replay-speed');
  const time = el('replay-time');
  let dragging = false;
  let duration = 0;
  let t = 0;

  const show = () => {
    time.textContent = `${t.toFixed(2)} / ${duration.toFixed(2)} s`;
  };
  function setDuration(d) {
    if (typeof d !== 'number' || !Number.isFinite(d)) return;
    duration = d;
    slider.max = String(d);
    seekTime.max = String(d);
    show();
  }
  function seek(to) {
    if (!Number.isFinite(to)) return;
    send({ type: 'seek', t: Math.max(0, duration > 0 ? Math.min(to, duration) : to) });
  }

  play.addEventListener('click', () => send({ type: 'play' }));
  pause.addEventListener('click', () => send({ type: 'pause' }));
  slider.addEventListener('input', () => {
    dragging = true;
    time.textContent = `${Number(slider.value).toFixed(2)} / ${duration.toFixed(2)} s`;
  });
  slider.addEventListener('change', () => {
    dragging = false;
    seek(Number(slider.value));
  });
  seekGo.addEventListener('click', () => seek(Number(seekTime.value)));
  seekTime.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') seek(Number(seekTime.value));
  });
  speed.addEventListener('change', () => send({ type: 'speed', value: Number(speed.value) }));

  return {
    setHello(hello) {
      box.hidden = !(hello && hello.mode === 'replay');
      if (hello) setDuration(hello.duration);
    },
    update(msg) {
      setDuration(msg.duration);
      if (typeof msg.t === 'number') t = msg.t;
      if (!dragging) slider.value = String(t);
      play.classList.toggle('active', msg.playing === true);
      pause.classList.toggle('active', msg.playing === false);
      if (typeof msg.speed === 'number') {
        const value = String(msg.speed);
        if (![...speed.options].some((o) => Number(o.value) === msg.speed)) {
          const o = document.createElement('option');
          o.value = value;
          o.textContent = `${value}x`;
          speed.appendChild(o);
        }
        if (document.activeElement !== speed) {
          for (const o of speed.options) o.selected = Number(o.value) === msg.speed;
        }
      }
      show();
    },
  };
}
