// SPDX-License-Identifier: MIT
// The viewer's entry (bundled with three.js into one script by bundle.cmake): reads the data the
// page carries, builds the scene, the error plot and the controls, runs the play loop, and
// exposes `window.landlocView`, a read-only status object for tests and curious users.
import { loadData, indexAt } from './data.js';
import { SceneView, droneColor } from './scene.js';
import { ErrorPlot } from './plot.js';

const state = {
  ready: false,
  error: null,
  model: null,
  view: null,
  plot: null,
  time: 0,
  playing: false,
  speed: 1,
  frames: 0,
  updateMs: null,
  renderMs: null,
  lastFrameMs: 0,
  frameMs: [],  // recent frame intervals, for the status object's smoothness figure
};

function fail(message) {
  state.error = message;
  const box = document.getElementById('failure');
  box.textContent = `landloc view: ${message}`;
  box.hidden = false;
}

function metricsText(model) {
  const s = model.summary;
  const cm = (v) => (typeof v === 'number' ? `${(100 * v).toFixed(1)} cm` : '—');
  const lines = [];
  if (model.kind === 'run') {
    lines.push(`l-RMSE ${cm(s.l_rmse_m)}, c-RMSE ${cm(s.c_rmse_m)}`);
    if (typeof s.landing_error_m === 'number') lines.push(`landing error ${cm(s.landing_error_m)}`);
    if (typeof s.round_period_s === 'number') lines.push(`round ${(1000 * s.round_period_s).toFixed(1)} ms`);
  } else {
    if (typeof s.mode === 'string') lines.push(`mode ${s.mode}`);
    if (s.rmse_m) lines.push(`RMSE 3d ${cm(s.rmse_m['3d'])}, xy ${cm(s.rmse_m.xy)}, z ${cm(s.rmse_m.z)}`);
    if (model.anchors.length === 0) lines.push('no anchor positions in summary.json');
  }
  lines.push(`${model.drones.length} ${model.kind === 'run' ? 'MDs' : 'drone'}, ${model.anchors.length} anchors, ` +
             `t ${model.begin.toFixed(1)}–${model.end.toFixed(1)} s`);
  const decimation = Math.max(...model.drones.map((d) => d.stride));
  if (decimation > 1) lines.push(`trails drawn from 1 in ${decimation} samples (all ${model.drones[0].t.length} kept)`);
  return lines;
}

function setTime(t) {
  const m = state.model;
  state.time = Math.min(m.end, Math.max(m.begin, t));
  document.getElementById('time').value = String(state.time);
}

function setPlaying(on) {
  if (on && state.time >= state.model.end) setTime(state.model.begin);
  state.playing = on;
  document.getElementById('play').innerHTML = on ? '&#10074;&#10074;' : '&#9654;';
}

function wireControls() {
  const m = state.model;
  const slider = document.getElementById('time');
  slider.min = String(m.begin);
  slider.max = String(m.end);
  slider.step = '0.01';
  slider.addEventListener('input', () => setTime(Number(slider.value)));
  document.getElementById('play').addEventListener('click', () => setPlaying(!state.playing));
  const speed = document.getElementById('speed');
  speed.addEventListener('change', () => { state.speed = Number(speed.value); });
  const follow = document.getElementById('follow');
  m.drones.forEach((d, k) => {
    const o = document.createElement('option');
    o.value = String(k);
    o.textContent = d.name;
    follow.appendChild(o);
  });
  follow.addEventListener('change', () => {
    const k = Number(follow.value);
    state.view.setFollow(k);
    state.plot.setHighlight(k);
  });
  const trail = document.getElementById('trail');
  trail.value = Number.isFinite(state.view.trailSeconds) ? String(state.view.trailSeconds) : 'Infinity';
  trail.addEventListener('change', () => {
    const v = Number(trail.value);
    state.view.show.trails = v !== 0;
    state.view.trailSeconds = v === 0 ? Infinity : v;
  });
  for (const key of ['truth', 'estimate', 'setpoint', 'ranges']) {
    const box = document.getElementById(`show-${key}`);
    box.addEventListener('change', () => { state.view.show[key] = box.checked; });
  }
  window.addEventListener('keydown', (e) => {
    // Selects, buttons and checkboxes keep their own keys (space would otherwise act twice).
    const t = e.target;
    if (t instanceof HTMLSelectElement || t instanceof HTMLButtonElement || (t instanceof HTMLInputElement && t.type === 'checkbox')) return;
    if (e.code === 'Space') {
      setPlaying(!state.playing);
      e.preventDefault();
    } else if (e.code === 'ArrowRight' || e.code === 'ArrowLeft') {
      if (e.target === slider) return;  // the slider steps itself
      setTime(state.time + (e.code === 'ArrowRight' ? 1 : -1) * (e.shiftKey ? 0.1 : 1));
    } else if (e.code === 'Home') {
      setTime(m.begin);
    }
  });
  window.addEventListener('resize', () => {
    state.view.resize();
    state.plot.resize();
  });
}

function frame(nowMs) {
  const m = state.model;
  if (state.lastFrameMs) {
    const dt = Math.min(0.25, (nowMs - state.lastFrameMs) / 1000);  // a hidden tab does not jump ahead
    state.frameMs.push(nowMs - state.lastFrameMs);
    if (state.frameMs.length > 60) state.frameMs.shift();
    if (state.playing) {
      setTime(state.time + dt * state.speed);
      if (state.time >= m.end) setPlaying(false);
    }
  }
  state.lastFrameMs = nowMs;
  const t0 = performance.now();
  state.view.update(state.time);
  const t1 = performance.now();
  state.view.render();
  state.updateMs = t1 - t0;
  state.renderMs = performance.now() - t1;
  const k = state.view.follow >= 0 ? state.view.follow : m.drones.length === 1 ? 0 : -1;
  let errorNow = NaN;
  if (k >= 0) {
    const d = m.drones[k];
    const i = indexAt(d.t, state.time);
    if (i >= 0) errorNow = d.error[i];
  }
  state.plot.draw(state.time, errorNow);
  const inWindow = m.evaluationWindow && state.time >= m.evaluationWindow[0] && state.time <= m.evaluationWindow[1];
  document.getElementById('clock').textContent =
    `t = ${state.time.toFixed(2)} s / ${m.end.toFixed(1)} s${inWindow ? ' (evaluated)' : ''}`;
  state.frames += 1;
  requestAnimationFrame(frame);
}

function exposeStatus() {
  const status = {
    get ready() { return state.ready; },
    get error() { return state.error; },
    get kind() { return state.model ? state.model.kind : null; },
    get time() { return state.time; },
    get begin() { return state.model ? state.model.begin : null; },
    get end() { return state.model ? state.model.end : null; },
    get playing() { return state.playing; },
    get speed() { return state.speed; },
    get follow() { return state.view ? state.view.follow : -1; },
    get frames() { return state.frames; },
    // Drones and anchors as the scene graph holds them (and how many are visible now).
    get scene() {
      if (!state.view) return null;
      const c = state.view.census();
      return {
        missionDrones: c.count['md-truth'],
        truthMarkers: c.count['md-truth'],
        estimateMarkers: c.count['md-estimate'],
        setpointMarkers: c.count['md-setpoint'],
        visibleTruth: c.visible['md-truth'],
        visibleEstimate: c.visible['md-estimate'],
        anchorsTrue: c.count['anchor-true'],
        anchorsAnnounced: c.count['anchor-announced'],
        rangeLines: state.view.visibleRanges,
        trailPoints: state.view.trailPoints,
      };
    },
    get samples() { return state.model ? state.model.drones.reduce((n, d) => n + d.t.length, 0) : 0; },
    get ranges() { return state.model && state.model.ranges ? state.model.ranges.n : 0; },
    get decimation() { return state.model ? Math.max(...state.model.drones.map((d) => d.stride)) : 1; },
    // The last frame's scene update (JS) and WebGL render calls, ms: what "smooth" rests on.
    get updateMs() { return state.updateMs; },
    get renderMs() { return state.renderMs; },
    get meanFrameMs() {
      const f = state.frameMs;
      return f.length ? f.reduce((a, b) => a + b, 0) / f.length : null;
    },
  };
  Object.defineProperty(window, 'landlocView', { value: Object.freeze(status), writable: false, configurable: false });
}

function start() {
  exposeStatus();
  try {
    const el = document.getElementById('landloc-data');
    state.model = loadData(el ? el.textContent : '');
  } catch (e) {
    fail(e.message);
    return;
  }
  const m = state.model;
  try {
    state.view = new SceneView(document.getElementById('scene'), m);
  } catch (e) {
    fail(`cannot draw the scene: WebGL is not available here (${e.message})`);
    return;
  }
  const colors = m.drones.map((d) => `#${droneColor(d.index, m.drones.length).getHexString()}`);
  state.plot = new ErrorPlot(document.getElementById('error-plot'), m, colors);
  const metrics = document.getElementById('metrics');
  for (const line of metricsText(m)) {
    const div = document.createElement('div');
    div.textContent = line;
    metrics.appendChild(div);
  }
  if (!m.ranges) {  // a replay: no ranges.csv
    document.querySelector('.key.range').parentElement.hidden = true;
    document.getElementById('show-ranges').parentElement.hidden = true;
  }
  if (!m.drones.some((d) => d.setpoint)) {
    document.querySelector('.key.cube').parentElement.hidden = true;
    document.getElementById('show-setpoint').parentElement.hidden = true;
  }
  if (!m.anchors.some((a) => a.landed) || m.summary.system === 'lps') {
    // Fixed or surveyed anchors: one position, the one the estimator uses.
    document.querySelector('.key.cone').parentElement.hidden = !m.anchors.some((a) => a.landed);
    document.querySelector('.key.cone').parentElement.lastChild.textContent = 'anchor (fixed)';
    document.querySelector('.key.ring').parentElement.lastChild.textContent = 'anchor position the EKF uses';
  }
  wireControls();
  setTime(m.evaluationWindow ? m.evaluationWindow[0] : m.begin);
  state.ready = true;
  requestAnimationFrame(frame);
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
