// uPlot strip charts of the series rows (x = sim time): last WINDOW_S seconds, redrawn <= 20 Hz.
import { throttledFrame } from './frame.js';
import uPlot from 'uplot';

export const WINDOW_S = 60;

const CHARTS = [
  { title: 'Tank energy [J]', series: [
    { key: 'energy', label: 'E_tank', stroke: '#4fc3f7', width: 1.6 },
    { key: 'e_min', label: 'E_min', stroke: '#ef5350', dash: [5, 4] },
    { key: 'e_max', label: 'E_max', stroke: '#66bb6a', dash: [5, 4] }] },
  { title: 'Tank scaling', series: [
    { key: 'alpha', label: 'alpha', stroke: '#ffca28' },
    { key: 'beta', label: 'beta', stroke: '#ba68c8' },
    { key: 'gamma', label: 'gamma', stroke: '#26c6da' }] },
  { title: 'Hand normal force [N]', series: [
    { key: 'force_desired', label: 'desired', stroke: '#b0bec5', dash: [5, 4] },
    { key: 'force_measured', label: 'measured', stroke: '#ff7043', width: 1.6 }] },
  { title: 'Passivity margin [J]', series: [
    { key: 'margin', label: 'margin', stroke: '#29b6f6', width: 1.6 }] },
  { title: 'Height [m]', series: [
    { key: 'com_z', label: 'CoM z', stroke: '#ffd54f' },
    { key: 'base_z', label: 'base z', stroke: '#a1887f' }] },
];

const fmt = (v, digits) => (v == null || !Number.isFinite(v) ? '-' : v.toFixed(digits));

function markerColor(kind) {
  if (kind === 'fell' || kind === 'contact_lost' || kind === 'body_removed') return 'rgba(239,83,80,0.75)';
  if (kind === 'damping_on' || kind === 'damping_off') return 'rgba(255,183,77,0.75)';
  return 'rgba(138,149,163,0.45)';
}

// First index with rows[i].t >= t (rows sorted by t).
function lowerBound(rows, t) {
  let lo = 0;
  let hi = rows.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (rows[mid].t < t) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

// createCharts(container, getRows() -> rows, getEvents() -> events) -> {markDirty()}
export function createCharts(container, getRows, getEvents) {
  const axis = {
    stroke: '#8a95a3',
    grid: { stroke: '#232930', width: 1 },
    ticks: { stroke: '#2c333c', width: 1, size: 4 },
    font: '11px system-ui, sans-serif',
  };

  // Vertical ticks at the events' times.
  const markerPlugin = {
    hooks: {
      draw: [(u) => {
        const events = getEvents();
        if (!events.length) return;
        const xmin = u.scales.x.min;
        const xmax = u.scales.x.max;
        const { ctx } = u;
        const top = u.bbox.top;
        const bottom = u.bbox.top + u.bbox.height;
        ctx.save();
        ctx.lineWidth = 1;
        for (const ev of events) {
          if (typeof ev.t !== 'number' || ev.t < xmin || ev.t > xmax) continue;
          const x = Math.round(u.valToPos(ev.t, 'x', true)) + 0.5;
          ctx.strokeStyle = markerColor(ev.kind);
          ctx.beginPath();
          ctx.moveTo(x, top);
          ctx.lineTo(x, bottom);
          ctx.stroke();
        }
        ctx.restore();
      }],
    },
  };

  const charts = CHARTS.map((def) => {
    const el = document.createElement('div');
    el.className = 'chart';
    container.appendChild(el);
    const opts = {
      title: def.title,
      width: Math.max(100, el.clientWidth),
      height: 80,
      pxAlign: false,
      scales: { x: { time: false } },
      cursor: { sync: { key: 'passid' }, drag: { x: true, y: false } },
      legend: { show: true, live: true },
      series: [
        { label: 't', value: (u, v) => fmt(v, 2) },
        ...def.series.map((s) => ({
          label: s.label,
          stroke: s.stroke,
          width: s.width || 1.2,
          dash: s.dash,
          spanGaps: false,
          points: { show: false },
          value: (u, v) => fmt(v, 3),
        })),
      ],
      axes: [
        { ...axis, size: 24 },
        { ...axis, size: 52 },
      ],
      plugins: [markerPlugin],
    };
    const empty = [[], ...def.series.map(() => [])];
    const plot = new uPlot(opts, empty, el);
    return { def, el, plot };
  });

  function fit(c) {
    const root = c.plot.root;
    const title = root.querySelector('.u-title');
    const legend = root.querySelector('.u-legend');
    const extra = (title ? title.offsetHeight : 0) + (legend ? legend.offsetHeight : 0);
    const width = Math.max(100, Math.floor(c.el.clientWidth));
    const height = Math.max(40, Math.floor(c.el.clientHeight - extra));
    if (width !== c.plot.width || height !== c.plot.height) c.plot.setSize({ width, height });
  }
  const ro = new ResizeObserver(() => charts.forEach(fit));
  charts.forEach((c) => ro.observe(c.el));

  function redraw() {
    const rows = getRows();
    const n = rows.length;
    const start = n ? lowerBound(rows, rows[n - 1].t - WINDOW_S) : 0;
    const m = n - start;
    const xs = new Array(m);
    for (let i = 0; i < m; i++) xs[i] = rows[start + i].t;
    for (const c of charts) {
      const data = [xs];
      for (const s of c.def.series) {
        const ys = new Array(m);
        for (let i = 0; i < m; i++) {
          const v = rows[start + i][s.key];
          ys[i] = typeof v === 'number' && Number.isFinite(v) ? v : null;
        }
        data.push(ys);
      }
      c.plot.setData(data, true);
      // the legend shows the newest values unless the cursor is over a chart
      if (m && !(c.plot.cursor.left >= 0)) c.plot.setLegend({ idx: m - 1 });
    }
  }

  const markDirty = throttledFrame(redraw);

  return { markDirty };
}
