// The control panel: colouring with its colour bar, ridge classes and thresholds, markers,
// view buttons and the picked vertex's values.
import { colorOf } from './colors.js';

const CSS = `
#jr-panel { position: fixed; top: 8px; left: 8px; width: 250px; max-height: calc(100vh - 16px); overflow-y: auto;
  background: rgba(20, 22, 28, 0.88); color: #e8e8e8; font: 12px/1.35 system-ui, sans-serif; padding: 8px 10px;
  border-radius: 6px; box-shadow: 0 2px 8px rgba(0,0,0,0.4); }
#jr-panel h1 { font-size: 13px; margin: 0 0 4px; word-break: break-all; }
#jr-panel h2 { font-size: 12px; margin: 10px 0 3px; color: #aab; text-transform: uppercase; letter-spacing: 0.05em; }
#jr-panel label { display: block; margin: 2px 0; cursor: pointer; }
#jr-panel select, #jr-panel input[type=number] { background: #2a2d35; color: #eee; border: 1px solid #555; border-radius: 3px; }
#jr-panel input[type=number] { width: 80px; }
#jr-panel input[type=range] { width: 100%; }
#jr-panel button { background: #3a3f4b; color: #eee; border: 1px solid #666; border-radius: 3px; padding: 3px 8px; margin: 2px 4px 2px 0; cursor: pointer; }
#jr-panel .sw { display: inline-block; width: 18px; height: 5px; margin: 0 6px 2px 0; vertical-align: middle; }
#jr-panel .dot { display: inline-block; width: 10px; height: 10px; border-radius: 50%; margin: 0 6px -1px 0; border: 1px solid #fff; }
#jr-info { white-space: pre; font: 11px/1.35 ui-monospace, monospace; background: #111; padding: 4px; border-radius: 3px; min-height: 1em; }
#jr-bar-title { margin-top: 4px; }
`;

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'style') e.style.cssText = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

const rgbCss = (c) => `rgb(${c[0]},${c[1]},${c[2]})`;

// A slider over the sorted values of a line measure: position p keeps the lines at or above
// the p-th percentile (the threshold is shown).
function percentileSlider(id, title, values, onChange) {
  const sorted = Float32Array.from(values).sort();
  const out = el('span', {}, '0');
  const input = el('input', { type: 'range', id, min: '0', max: '100', step: '1', value: '0' });
  input.addEventListener('input', () => {
    const p = Number(input.value);
    const t = p <= 0 || !sorted.length ? 0 : sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))];
    out.textContent = p <= 0 ? '0' : Number(t).toPrecision(3);
    onChange(t);
  });
  return el('div', {}, el('div', {}, `${title} \u2265 `, out), input);
}

export function buildPanel(ctx) {
  const { meta, quantities, view, ridge, markers, umbilics, arrays } = ctx;
  document.head.append(el('style', {}, CSS));
  const panel = el('div', { id: 'jr-panel' });
  panel.append(el('h1', {}, meta.title || 'jetridge'));
  panel.append(el('div', {}, `${meta.vertices} vertices, ${meta.faces} triangles`));

  // Colouring
  const bar = el('canvas', { id: 'jr-bar', width: '230', height: '14', style: 'width: 230px; height: 14px; display: block;' });
  const barTitle = el('div', { id: 'jr-bar-title' });
  const barLabels = el('div', { id: 'jr-bar-labels', style: 'display: flex; justify-content: space-between;' });
  const lo = el('input', { type: 'number', id: 'jr-lo', step: 'any' });
  const hi = el('input', { type: 'number', id: 'jr-hi', step: 'any' });
  const rangeRow = el('div', { id: 'jr-range' }, 'range ', lo, ' ', hi);
  const applyRange = () => {
    const a = Number(lo.value), b = Number(hi.value);
    if (Number.isFinite(a) && Number.isFinite(b) && a < b) ctx.setRange(a, b);
  };
  lo.addEventListener('change', applyRange);
  hi.addEventListener('change', applyRange);
  if (quantities.length) {
    const select = el('select', { id: 'jr-quantity' }, el('option', { value: 'shaded' }, 'shaded (no colour)'));
    for (const q of quantities) select.append(el('option', { value: q.name }, q.label));
    select.value = view.quantity;
    select.addEventListener('change', () => ctx.setQuantity(select.value));
    panel.append(el('h2', {}, 'Colour'), select, barTitle, bar, barLabels, rangeRow,
      el('button', { id: 'jr-range-reset', onclick: () => ctx.setQuantity(view.quantity) }, 'default range'));
  }

  // Ridges
  if (arrays.segment_class && arrays.segment_class.length) {
    panel.append(el('h2', {}, 'Ridges'));
    const counts = [0, 0, 0, 0];
    for (const c of arrays.segment_class) ++counts[c];
    meta.palette.ridge_class.forEach((c, i) => {
      if (!counts[i]) return;
      const box = el('input', { type: 'checkbox', id: `jr-class-${i}` });
      box.checked = ridge.classes[i];
      box.addEventListener('change', () => { ridge.classes[i] = box.checked; ctx.updateRidges(); });
      panel.append(el('label', {}, box, el('span', { class: 'sw', style: `background: ${rgbCss(c)}` }), `${meta.palette.ridge_class_name[i]} (${counts[i]} segments)`));
    });
    const crest = el('input', { type: 'checkbox', id: 'jr-crest' });
    crest.addEventListener('change', () => { ridge.crestOnly = crest.checked; ctx.updateRidges(); });
    panel.append(el('label', {}, crest, 'crest lines only'));
    panel.append(percentileSlider('jr-strength', 'strength', arrays.line_strength, (t) => { ridge.strength = t; ctx.updateRidges(); }));
    panel.append(percentileSlider('jr-sharpness', 'sharpness', arrays.line_sharpness, (t) => { ridge.sharpness = t; ctx.updateRidges(); }));
  }

  // The certified graph of a parametric surface
  if (ctx.graph) {
    const g = ctx.graph, c = g.counts;
    const dot = (name) => el('span', { class: 'dot', style: `background: ${rgbCss(meta.palette.graph[name])}` });
    const show = el('input', { type: 'checkbox', id: 'jr-graph' });
    show.checked = true;
    show.addEventListener('change', () => ctx.showGraph(show.checked));
    const domain = el('input', { type: 'checkbox', id: 'jr-domain' });
    domain.addEventListener('change', () => ctx.setDomainView(domain.checked));
    panel.append(el('h2', {}, 'Certified ridge graph'),
      el('div', {}, `${g.vertices} vertices, ${g.edges} edges${meta.graph.complete ? '' : ' (partial: time limit)'}`),
      el('label', {}, show, 'show the graph (edges blue / red by Sign_ridge)'),
      el('label', {}, domain, 'over the domain (u, v), as thesis Fig. 7.4'),
      ...['umbilic-3', 'umbilic-1', 'purple', 'critical'].filter((k) => c[k]).map((k) => el('div', {}, dot(k), `${k} ${c[k]}`)));
  }

  // Markers
  const markerBoxes = [];
  const addMarker = (key, text, color) => {
    const box = el('input', { type: 'checkbox', id: `jr-marker-${key}` });
    box.checked = markers[key];
    box.addEventListener('change', () => { markers[key] = box.checked; ctx.updateMarkers(); });
    markerBoxes.push(el('label', {}, box, color ? el('span', { class: 'dot', style: `background: ${rgbCss(color)}` }) : '', text));
  };
  if (umbilics.length) {
    for (const t of ['lemon', 'monstar', 'star']) {
      const n = umbilics.filter((u) => u.type === t).length;
      if (n) addMarker(t, `${t} ${n}`, meta.palette.umbilic[t]);
    }
    const n3 = umbilics.filter((u) => u.ridges === 3).length;
    addMarker('r1', `1-ridge umbilics ${umbilics.length - n3} (spheres)`);
    addMarker('r3', `3-ridge umbilics ${n3} (octahedra)`);
    addMarker('onLines', `only umbilics ending a ridge line (${umbilics.filter((u) => u.on_line).length})`);
  }
  if (arrays.turning && arrays.turning.length) addMarker('turning', `turning points ${arrays.turning.length / 3}`, meta.palette.turning);
  if (arrays.purple && arrays.purple.length) addMarker('purple', `purple points ${arrays.purple.length / 3}`, meta.palette.purple);
  if (markerBoxes.length) panel.append(el('h2', {}, 'Markers'), ...markerBoxes);

  // View
  panel.append(el('h2', {}, 'View'));
  if (meta.arrays.d1) {
    const dirs = el('input', { type: 'checkbox', id: 'jr-directions' });
    dirs.addEventListener('change', () => ctx.showDirections(dirs.checked));
    panel.append(el('label', {}, dirs, 'principal directions (d1 blue, d2 red)'));
  }
  panel.append(el('button', { id: 'jr-reset', onclick: ctx.reset }, 'reset view'),
    el('button', { id: 'jr-screenshot', onclick: ctx.screenshot }, 'screenshot'));
  panel.append(el('div', { style: 'color: #99a; margin-top: 4px;' }, 'drag: orbit, right drag: pan, wheel: zoom; click: a vertex\u2019s values'));
  const info = el('div', { id: 'jr-info' }, '');
  panel.append(el('h2', {}, 'Vertex'), info);
  document.body.append(panel);

  return {
    showInfo(text) { info.textContent = text; },
    updateBar() {
      const q = quantities.find((x) => x.name === view.quantity);
      const show = !!q;
      bar.style.display = show ? 'block' : 'none';
      barLabels.style.display = show ? 'flex' : 'none';
      rangeRow.style.display = show ? '' : 'none';
      barTitle.style.display = show ? '' : 'none';
      if (!q) return;
      const g = bar.getContext('2d');
      barLabels.replaceChildren();
      if (q.map === 'categorical') {
        barTitle.textContent = q.label;
        g.clearRect(0, 0, bar.width, bar.height);
        const entries = [...meta.palette.flags, { name: 'none', rgb: meta.palette.no_flag }];
        const w = bar.width / entries.length;
        entries.forEach((e, i) => { g.fillStyle = rgbCss(e.rgb); g.fillRect(i * w, 0, w, bar.height); });
        barLabels.style.flexWrap = 'wrap';
        for (const e of entries) barLabels.append(el('span', { style: `color: ${rgbCss(e.rgb)}; margin-right: 6px;` }, e.name));
        rangeRow.style.display = 'none';
        return;
      }
      const r = view.range;
      barTitle.textContent = `${q.label}: ${ctx.rangeLabel(r[0])} to ${ctx.rangeLabel(r[1])}`;
      for (let x = 0; x < bar.width; ++x) {
        const v = r[0] + ((x + 0.5) / bar.width) * (r[1] - r[0]);
        g.fillStyle = rgbCss(colorOf(meta.palette, q.map, v, r));
        g.fillRect(x, 0, 1, bar.height);
      }
      barLabels.append(el('span', {}, ctx.rangeLabel(r[0])));
      if (r[0] < 0 && r[1] > 0) barLabels.append(el('span', {}, '0'));
      barLabels.append(el('span', {}, ctx.rangeLabel(r[1])));
      lo.value = Number(r[0].toPrecision(4));
      hi.value = Number(r[1].toPrecision(4));
    },
  };
}
