// The page's chrome: styles, the control bar (play, pause, time slider, speed), the layer switches,
// the legend and the status element the end-to-end test reads.
import { COLOURS, labelColour, labelName } from './colours.js';

const CSS = `
html,body{margin:0;height:100%;overflow:hidden;font:13px/1.35 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;color:#222;background:#f4f6f9}
#tg-canvas{position:absolute;inset:0}
.tg-panel{position:absolute;background:rgba(255,255,255,.92);border-radius:8px;box-shadow:0 1px 6px rgba(0,0,0,.18);padding:8px 10px}
#tg-head{top:10px;left:10px;max-width:360px}
#tg-head h1{font-size:15px;margin:0 0 2px}
#tg-head .sub{color:#555}
#tg-layers{top:10px;right:10px;min-width:170px}
#tg-layers label{display:block;cursor:pointer;white-space:nowrap}
#tg-legend{bottom:66px;right:10px;min-width:170px;max-width:240px;max-height:calc(100vh - 360px);overflow:auto}
#tg-find{width:100%;box-sizing:border-box;font:inherit;margin:3px 0}
#tg-find-results button{font:inherit;font-size:11px;margin:1px 2px;border:1px solid #bbb;background:#fff;border-radius:4px;cursor:pointer}
#tg-controls label{white-space:nowrap}
.tg-key{display:flex;align-items:center;gap:6px;margin:1px 0}
.tg-sw{display:inline-block;width:14px;height:10px;border-radius:2px;border:1px solid rgba(0,0,0,.25)}
.tg-sw.dot{width:10px;border-radius:50%}
.tg-sw.dia{width:8px;height:8px;transform:rotate(45deg);border-radius:0}
.tg-sw.line{height:3px;border:0}
.tg-bar{width:150px;height:10px;border-radius:2px;border:1px solid rgba(0,0,0,.25)}
#tg-graph-panel{bottom:66px;left:10px}
#tg-graph-panel h2,#tg-legend h2,#tg-layers h2{font-size:12px;margin:0 0 4px;text-transform:uppercase;letter-spacing:.04em;color:#555}
.tg-tabs button{font:inherit;font-size:11px;margin:0 3px 4px 0;border:1px solid #bbb;background:#fff;border-radius:4px;padding:1px 6px;cursor:pointer}
.tg-tabs button.on{background:#333;color:#fff;border-color:#333}
.tg-graph-edge{stroke-width:1.2;opacity:.8}
.tg-graph-label{font-size:8px;fill:#fff;font-weight:600;pointer-events:none}
#tg-controls{left:10px;right:10px;bottom:10px;display:flex;align-items:center;gap:10px}
#tg-controls button{font:inherit;width:70px;padding:3px 0;border-radius:5px;border:1px solid #888;background:#fff;cursor:pointer}
#tg-slider{flex:1}
#tg-time{font-variant-numeric:tabular-nums;min-width:150px;text-align:right}
#tg-trace{top:10px;left:380px;max-width:330px;max-height:40vh;overflow:auto}
#tg-trace table{border-collapse:collapse;font-size:12px}
#tg-trace td{padding:0 6px 0 0;vertical-align:top}
#tg-trace td:not(:last-child){white-space:nowrap}
.tg-v-reached{color:#1b7a1b;font-weight:600}
.tg-v-bad{color:#b00020;font-weight:600}
#tg-error{top:50%;left:50%;transform:translate(-50%,-50%);color:#a00;display:none;max-width:60%}
`;

function div(id, cls, parent, html = '') {
  const d = document.createElement('div');
  if (id) d.id = id;
  if (cls) d.className = cls;
  d.innerHTML = html;
  (parent || document.body).appendChild(d);
  return d;
}

export function installStyle() {
  const s = document.createElement('style');
  s.textContent = CSS;
  document.head.appendChild(s);
}

export function buildHeader(scene, plan, counts) {
  const cost = plan && plan.cost ? plan.cost : null;
  const head = div('tg-head', 'tg-panel');
  const h1 = document.createElement('h1');
  h1.textContent = `tensegrone · ${scene.name}`;
  head.appendChild(h1);
  const sub = document.createElement('div');
  sub.className = 'sub';
  const plural = (n, word) => `${n} ${word}${n === 1 ? '' : 's'}`;
  const parts = [plural(counts.obstacles, 'obstacle'), plural(counts.roll_steps, 'roll step'), plural(counts.flights, 'flight')];
  if (cost) parts.push(`energy ${Number(cost.energy).toFixed(1)}`, `${Number(cost.duration_s).toFixed(1)} s`);
  if (plan && plan.status) parts.unshift(plan.status);
  sub.textContent = parts.join(' · ');
  head.appendChild(sub);
}

/// Checkboxes that switch layers on and off; `layers` maps a name to {label, objects, on}; `force`
/// maps a name to true / false (from the URL's on= and off= options).
export function buildLayerSwitches(layers, force = {}) {
  const panel = div('tg-layers', 'tg-panel', null, '<h2>Layers</h2>');
  for (const [name, layer] of Object.entries(layers)) {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = name in force ? force[name] : layer.on !== false;
    box.dataset.layer = name;
    const apply = () => layer.objects.forEach((o) => {
      if (o && 'visible' in o) o.visible = box.checked;
      else if (o && o.style) o.style.display = box.checked ? '' : 'none';
    });
    box.onchange = apply;
    apply();
    label.appendChild(box);
    label.append(` ${layer.label}`);
    panel.appendChild(label);
  }
}

function key(parent, swatchClass, colour, text) {
  const row = div(null, 'tg-key', parent);
  const sw = document.createElement('span');
  sw.className = `tg-sw ${swatchClass}`;
  sw.style.background = colour;
  row.appendChild(sw);
  row.append(text);
}

/// At most this many tops are listed in the legend; the others are summarized, with a search box.
export const LEGEND_TOPS = 12;

/// The legend; `find(id)` shows a top (the search box's results call it). Returns how many tops it lists.
export function buildLegend(scene, dMax, find, withTrace) {
  const panel = div('tg-legend', 'tg-panel', null, '<h2>Legend</h2>');
  const labels = ['air'];
  if (scene.ground_rollable) labels.push('ground');
  const su = scene.surfaces;
  const tops = su.id.map((id, k) => ({ id, height: su.height[k] })).filter((s) => s.id !== 'ground');
  tops.slice(0, LEGEND_TOPS).forEach((s) => labels.push(s.id));
  labels.forEach((l) => key(panel, '', labelColour(l), labelName(l)));
  if (tops.length > LEGEND_TOPS) {
    const more = div('tg-legend-more', 'tg-key', panel);
    more.textContent = `… ${tops.length - LEGEND_TOPS} more tops (colours repeat by label)`;
    const box = document.createElement('input');
    box.id = 'tg-find';
    box.type = 'search';
    box.placeholder = `find a top (${tops.length} in all)`;
    const results = div('tg-find-results', null, panel);
    panel.insertBefore(box, results);
    box.oninput = () => {
      results.textContent = '';
      const q = box.value.replace(/^\s*top\s*/i, '').trim();
      if (!q) return;
      tops.filter((s) => String(s.id).startsWith(q)).slice(0, 8).forEach((s) => {
        const b = document.createElement('button');
        b.textContent = `top ${s.id} · ${Number(s.height).toFixed(1)} m`;
        b.onclick = () => find(s.id);
        results.appendChild(b);
      });
    };
    box.onkeydown = (e) => {
      if (e.key === 'Enter' && results.firstChild) results.firstChild.click();
    };
  }
  key(panel, 'dot', '#888', 'guard');
  key(panel, 'dia', '#888', 'bridge');
  key(panel, '', COLOURS.takeoff, 'takeoff face');
  key(panel, '', COLOURS.otherFace, 'other contact face');
  key(panel, 'line', COLOURS.flight, 'flight B-spline');
  key(panel, 'dot', COLOURS.control, 'control point');
  key(panel, 'line', COLOURS.guide, 'guide path');
  key(panel, 'line', COLOURS.roadmapGuide, 'roadmap guide, before shortening (dashed)');
  key(panel, 'line', COLOURS.region, 'roadmap query region');
  if (dMax > 0) {
    const row = div(null, 'tg-key', panel);
    const bar = document.createElement('span');
    bar.className = 'tg-bar';
    bar.style.background = 'linear-gradient(90deg,rgb(120,20,30) 0 6%,rgb(215,48,39) 6%,rgb(252,141,89),rgb(254,224,144),rgb(145,191,219),rgb(69,117,180))';
    row.appendChild(bar);
    row.append(` ESDF 0–${dMax.toFixed(1)} m at z ${scene.esdf.z.toFixed(2)}`);
  }
  if (withTrace) {
    key(panel, 'line', COLOURS.measured, 'measured path (trace)');
    key(panel, 'dot', COLOURS.planned, 'planned roll step');
    key(panel, 'dot', COLOURS.measured, 'measured roll step');
    key(panel, 'line', COLOURS.simRod, 'simulated robot');
  }
  return Math.min(tops.length, LEGEND_TOPS);
}

export function buildGraphHost() {
  return div('tg-graph-panel', 'tg-panel', null, '<h2>Connectivity graph</h2>');
}

/// The control bar; returns its elements.
export function buildControls() {
  const bar = div('tg-controls', 'tg-panel');
  const play = document.createElement('button');
  play.id = 'tg-play';
  const slider = document.createElement('input');
  slider.type = 'range';
  slider.id = 'tg-slider';
  slider.min = '0';
  slider.max = '1000';
  slider.value = '0';
  const speed = document.createElement('select');
  speed.id = 'tg-speed';
  [0.5, 1, 2, 4, 8].forEach((s) => {
    const o = document.createElement('option');
    o.value = String(s);
    o.textContent = `${s}×`;
    speed.appendChild(o);
  });
  speed.value = '2';
  const time = document.createElement('span');
  time.id = 'tg-time';
  const followLabel = document.createElement('label');
  const follow = document.createElement('input');
  follow.type = 'checkbox';
  follow.id = 'tg-follow';
  followLabel.append(follow, ' follow robot');
  bar.append(play, slider, speed, followLabel, time);
  return { play, slider, speed, time, follow };
}

export function showError(message) {
  const e = div('tg-error', 'tg-panel');
  e.style.display = 'block';
  e.textContent = message;
}

/// The hidden status element (JSON) read by tests through --dump-dom.
export function statusElement() {
  const pre = document.createElement('pre');
  pre.id = 'tg-status';
  pre.hidden = true;
  document.body.appendChild(pre);
  return pre;
}

/// The trace panel: which run, its verdict and reason, end error, and each leg's verdict.
export function buildTracePanel(trace) {
  const panel = div('tg-trace', 'tg-panel', null, '<h2>Simulation trace</h2>');
  const verdict = (v) => {
    const span = document.createElement('span');
    span.className = v === 'reached' ? 'tg-v-reached' : 'tg-v-bad';
    span.textContent = v;
    return span;
  };
  const head = div('tg-trace-run', null, panel);
  head.append(`run ${trace.run} of ${trace.runs} (seed ${trace.seed}${trace.perturb ? `, ${trace.perturb}` : ''}): `,
    verdict(trace.verdict));
  const detail = div(null, 'sub', panel);
  detail.textContent = `end error ${Number(trace.end_error_m).toFixed(3)} m · rolled ${Number(trace.rolled_m).toFixed(2)} m`
    + ` · ${Number(trace.sim_s).toFixed(1)} s simulated${trace.reason ? ` · ${trace.reason}` : ''}`;
  const table = document.createElement('table');
  table.id = 'tg-trace-legs';
  (trace.legs || []).forEach((l) => {
    const tr = table.insertRow();
    tr.insertCell().textContent = `leg ${l.segment}`;
    tr.insertCell().appendChild(verdict(l.verdict));
    tr.insertCell().textContent = `${Number(l.end_error_m).toFixed(3)} m`;
    tr.insertCell().textContent = l.reason || '';
  });
  panel.appendChild(table);
  return panel;
}
