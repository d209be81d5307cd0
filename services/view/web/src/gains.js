// Gains panel: a component's parameters (from "param"), an editor sending set_param, the verdict.

const DEFAULT_COMPONENT = 'controller';

function fmtNum(v) {
  if (typeof v !== 'number') return String(v);
  if (!Number.isFinite(v)) return String(v);
  return String(Number(v.toPrecision(6)));
}
const fmtList = (x) => (Array.isArray(x) ? x.map(fmtNum).join(', ') : x == null ? '' : fmtNum(x));

function isText(desc) {
  return !!desc && (!Array.isArray(desc.values) || desc.values.length === 0) && typeof desc.text === 'string' && desc.text !== '';
}
function shownValue(desc) {
  return isText(desc) ? desc.text : fmtList(desc.values);
}
// Full precision, as the editor gets it.
function editValue(desc) {
  return isText(desc) ? desc.text : (desc.values || []).map(String).join(', ');
}
function rangeText(desc) {
  const lo = fmtList(desc.min_value);
  const hi = fmtList(desc.max_value);
  return lo === '' && hi === '' ? '' : `${lo}..${hi}`;
}
function tooltip(desc) {
  const parts = [];
  if (desc.doc) parts.push(desc.doc);
  if (desc.size != null) parts.push(`size ${desc.size}`);
  if (desc.changeable_while_active === false) parts.push('not changeable at run time');
  if (desc.kind && desc.kind !== 'declared') parts.push(`last: ${desc.kind}${desc.reason ? ` (${desc.reason})` : ''}`);
  return parts.join('\n');
}

// createGains(send(obj) -> bool) -> {onParam(msg), onVerdict(msg)}
export function createGains(send) {
  const el = (id) => document.getElementById(id);
  const select = el('gain-component');
  const filter = el('gain-filter');
  const tbody = document.querySelector('#gain-table tbody');
  const nameIn = el('gain-name');
  const valueIn = el('gain-value');
  const setBtn = el('gain-set');
  const verdictEl = el('gain-verdict');

  const descs = new Map(); // component -> Map(name -> merged description)
  let component = '';
  let userPicked = false;
  let trByName = new Map();
  let rebuildPending = false;

  function showVerdict(cls, text) {
    verdictEl.className = `verdict verdict-${cls}`;
    verdictEl.textContent = text;
  }

  function fillRow(tr, desc) {
    const [name, value, unit, range] = tr.children;
    name.textContent = desc.name;
    value.textContent = shownValue(desc);
    unit.textContent = desc.unit || '';
    range.textContent = rangeText(desc);
    tr.title = tooltip(desc);
    tr.classList.toggle('g-fixed', desc.changeable_while_active === false);
  }

  // Rows are kept per component and name (the filter hides them, a rebuild reorders them), so
  // a row element stays attached while its parameter is shown.
  const rowCache = new Map(); // component -> Map(name -> tr)
  function rowFor(c, n, desc) {
    let byName = rowCache.get(c);
    if (!byName) rowCache.set(c, (byName = new Map()));
    let tr = byName.get(n);
    if (!tr) {
      tr = document.createElement('tr');
      tr.className = 'g-row';
      tr.dataset.name = n;
      for (const cls of ['g-name', 'g-value', 'g-unit', 'g-range']) {
        const td = document.createElement('td');
        td.className = cls;
        tr.appendChild(td);
      }
      byName.set(n, tr);
    }
    fillRow(tr, desc);
    return tr;
  }

  function rebuild() {
    rebuildPending = false;
    const byName = descs.get(component);
    const needle = filter.value.trim().toLowerCase();
    trByName = new Map();
    const shown = [];
    if (byName) {
      for (const n of [...byName.keys()].sort()) {
        const desc = byName.get(n);
        if (needle && !n.toLowerCase().includes(needle) && !(desc.doc || '').toLowerCase().includes(needle)) continue;
        const tr = rowFor(component, n, desc);
        tr.classList.toggle('g-selected', n === nameIn.value.trim());
        trByName.set(n, tr);
        shown.push(tr);
      }
    }
    // replace only when the shown rows changed (keeps scroll position and element identity)
    const current = tbody.children;
    if (current.length !== shown.length || shown.some((tr, i) => current[i] !== tr)) tbody.replaceChildren(...shown);
  }
  function scheduleRebuild() {
    if (rebuildPending) return;
    rebuildPending = true;
    requestAnimationFrame(rebuild);
  }

  function addComponent(c) {
    if (descs.has(c)) return;
    descs.set(c, new Map());
    const names = [...descs.keys()].sort();
    select.replaceChildren(...names.map((n) => {
      const o = document.createElement('option');
      o.value = n;
      o.textContent = n;
      return o;
    }));
    if (!component || (!userPicked && c === DEFAULT_COMPONENT)) component = c;
    select.value = component;
    scheduleRebuild();
  }

  function flash(tr, cls) {
    tr.classList.remove('g-flash', 'g-rejected');
    tr.classList.add(cls);
    setTimeout(() => tr.classList.remove(cls), 1200);
  }

  select.addEventListener('change', () => {
    component = select.value;
    userPicked = true;
    scheduleRebuild();
  });
  filter.addEventListener('input', scheduleRebuild);
  tbody.addEventListener('click', (e) => {
    const tr = e.target.closest('tr.g-row');
    if (!tr) return;
    const desc = descs.get(component)?.get(tr.dataset.name);
    if (!desc) return;
    nameIn.value = desc.name;
    valueIn.value = editValue(desc);
    for (const other of tbody.querySelectorAll('tr.g-selected')) other.classList.remove('g-selected');
    tr.classList.add('g-selected');
    valueIn.focus();
    valueIn.select();
  });

  function submit() {
    const name = nameIn.value.trim();
    const raw = valueIn.value.trim();
    if (!component || !name) {
      showVerdict('error', 'choose a component and a parameter');
      return;
    }
    const desc = descs.get(component)?.get(name);
    const parts = raw.split(/[\s,;]+/).filter(Boolean);
    const nums = parts.map(Number);
    const numeric = parts.length > 0 && nums.every(Number.isFinite);
    const msg = { type: 'set_param', component, name };
    if (isText(desc) || (!desc && !numeric)) {
      msg.text = raw;
    } else if (numeric) {
      msg.values = nums;
    } else {
      showVerdict('error', `"${raw}" is not a comma-separated list of numbers`);
      return;
    }
    if (!send(msg)) {
      showVerdict('error', 'not connected: nothing sent');
      return;
    }
    showVerdict('pending', `sent ${component} ${name} = ${msg.text ?? fmtList(msg.values)}, waiting for the verdict`);
  }
  setBtn.addEventListener('click', submit);
  for (const input of [nameIn, valueIn]) {
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') submit();
    });
  }

  return {
    onParam(msg) {
      if (typeof msg.component !== 'string' || typeof msg.name !== 'string') return;
      addComponent(msg.component);
      const byName = descs.get(msg.component);
      const prev = byName.get(msg.name);
      const desc = { ...(prev || {}), ...msg };
      if (msg.kind === 'rejected' && prev) {
        // a rejected request's values are not the parameter's: keep the current ones
        desc.values = prev.values;
        desc.text = prev.text;
      }
      byName.set(msg.name, desc);
      if (msg.component !== component) return;
      const tr = trByName.get(msg.name);
      if (!tr) {
        scheduleRebuild();
        return;
      }
      fillRow(tr, desc);
      if (msg.kind === 'accepted') flash(tr, 'g-flash');
      else if (msg.kind === 'rejected') flash(tr, 'g-rejected');
    },
    onVerdict(v) {
      const what = `${v.component ?? ''} ${v.name ?? ''}`.trim();
      const values = Array.isArray(v.values) && v.values.length ? ` = ${fmtList(v.values)}` : '';
      const reason = v.reason ? `: ${v.reason}` : '';
      showVerdict(v.kind || 'error', `${v.kind || 'verdict'}: ${what}${values}${reason}`);
    },
  };
}
