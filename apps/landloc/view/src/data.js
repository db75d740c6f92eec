// SPDX-License-Identifier: MIT
// The run's data as `landloc view` inlined it (apps/landloc/view/view_inputs.cpp: every sample of
// the md<j>.csv / replay.csv files and of ranges.csv), turned into typed arrays, plus the look-ups
// the scene needs at a time t. Decimation happens here, on load: the file keeps every sample.

// Arrays of numbers or nulls (a diverged estimate, missing mocap) → typed arrays with NaN.
function typed(values, Type) {
  const a = new Type(values.length);
  for (let i = 0; i < values.length; ++i) a[i] = values[i] === null ? NaN : values[i];
  return a;
}

function point(v) {
  return Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number') ? v : null;
}

// Index of the last sample at or before `time`; -1 before the first.
export function indexAt(t, time) {
  let lo = 0;
  let hi = t.length - 1;
  if (t.length === 0 || time < t[0]) return -1;
  if (time >= t[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (t[mid] <= time) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// Position of a 3-vector series at `time` (linear between samples); false where unknown.
export function sampleAt(series, t, time, out) {
  if (!series) return false;
  const i = indexAt(t, time);
  if (i < 0) return false;
  const j = Math.min(i + 1, t.length - 1);
  const f = j > i && t[j] > t[i] ? Math.min(1, (time - t[i]) / (t[j] - t[i])) : 0;
  for (let k = 0; k < 3; ++k) {
    const a = series[3 * i + k];
    const b = series[3 * j + k];
    out[k] = Number.isFinite(b) ? a + f * (b - a) : a;
  }
  return Number.isFinite(out[0]) && Number.isFinite(out[1]) && Number.isFinite(out[2]);
}

// Every `stride`-th sample and the last: what a trail draws. Gaps (NaN) take the nearest known
// point before them (after them at the start), so that no NaN reaches the GPU buffers.
export function decimated(series, n, stride) {
  const idx = [];
  for (let i = 0; i < n; i += stride) idx.push(i);
  if (idx[idx.length - 1] !== n - 1) idx.push(n - 1);
  const out = new Float32Array(3 * idx.length);
  const known = (i) => Number.isFinite(series[3 * i]) && Number.isFinite(series[3 * i + 1]) && Number.isFinite(series[3 * i + 2]);
  let last = -1;
  for (let i = 0; i < n && last < 0; ++i) if (known(i)) last = i;
  if (last < 0) return null;
  idx.forEach((i, c) => {
    if (known(i)) last = i;
    out.set(series.subarray(3 * last, 3 * last + 3), 3 * c);
  });
  return out;
}

// How many points of a trail decimated by `stride` lie at or before sample i.
export function trailCount(i, n, stride) {
  if (i < 0) return 0;
  if (i >= n - 1) return Math.ceil(n / stride) + ((n - 1) % stride === 0 ? 0 : 1);
  return Math.floor(i / stride) + 1;
}

// All trails together stay within this many points: a 128-MD hour still draws smoothly.
export const kTrailPointBudget = 400000;

export function loadData(text) {
  let raw;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    throw new Error(`the page's data is not valid JSON (${e.message})`);
  }
  if (!raw || raw.format !== 1 || !Array.isArray(raw.drones) || raw.drones.length === 0) {
    throw new Error('the page holds no drones (format 1 expected)');
  }
  const anchors = (raw.anchors || []).map((a) => ({
    id: a.id,
    announced: point(a.announced),
    landed: point(a.landed),
    target: point(a.target),
    failed: !!a.failed,
  }));
  const seriesCount = raw.drones.length * 2;
  const perSeries = Math.max(500, Math.floor(kTrailPointBudget / seriesCount));
  let begin = Infinity;
  let end = -Infinity;
  const drones = raw.drones.map((d, index) => {
    const t = typed(d.t, Float64Array);
    const n = t.length;
    if (n === 0) throw new Error(`${d.name}: no samples`);
    const truth = d.truth ? typed(d.truth, Float32Array) : null;
    const estimate = d.estimate ? typed(d.estimate, Float32Array) : null;
    const setpoint = d.setpoint ? typed(d.setpoint, Float32Array) : null;
    for (const [name, s] of [['truth', truth], ['estimate', estimate], ['setpoint', setpoint]]) {
      if (s && s.length !== 3 * n) throw new Error(`${d.name}: ${name} has ${s.length / 3} samples, t has ${n}`);
    }
    const error = new Float32Array(n);
    for (let i = 0; i < n; ++i) {
      if (!truth || !estimate) {
        error[i] = NaN;
        continue;
      }
      const dx = estimate[3 * i] - truth[3 * i];
      const dy = estimate[3 * i + 1] - truth[3 * i + 1];
      const dz = estimate[3 * i + 2] - truth[3 * i + 2];
      error[i] = Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
    begin = Math.min(begin, t[0]);
    end = Math.max(end, t[n - 1]);
    const stride = Math.max(1, Math.ceil(n / perSeries));
    return {
      name: d.name,
      index,
      joinedLate: !!d.joined_late,
      evaluationWindow: Array.isArray(d.evaluation_window_s) ? d.evaluation_window_s : null,
      t,
      truth,
      estimate,
      setpoint,
      error,
      stride,
      truthTrail: truth ? decimated(truth, n, stride) : null,
      estimateTrail: estimate ? decimated(estimate, n, stride) : null,
    };
  });
  let ranges = null;
  if (raw.ranges && Array.isArray(raw.ranges.t) && raw.ranges.t.length > 0) {
    const r = raw.ranges;
    const n = r.t.length;
    // Sorted by time once (ranges.csv is grouped by MD), so a window is two binary searches.
    const order = Array.from({ length: n }, (_, i) => i).sort((a, b) => r.t[a] - r.t[b]);
    ranges = {
      n,
      t: Float64Array.from(order, (i) => r.t[i]),
      md: Int32Array.from(order, (i) => r.md[i]),
      anchor: Int32Array.from(order, (i) => r.anchor[i]),
      range: Float32Array.from(order, (i) => r.range[i]),
      anchorPos: new Float32Array(3 * n),
      mdPos: new Float32Array(3 * n),
    };
    order.forEach((i, k) => {
      for (let c = 0; c < 3; ++c) {
        ranges.anchorPos[3 * k + c] = r.anchor_pos[3 * i + c];
        ranges.mdPos[3 * k + c] = r.md_pos[3 * i + c];
      }
    });
  }
  const summary = raw.summary || {};
  // "The ranges of the current instant": one round of the TDMA schedule (every MD hears every AD once).
  const round = typeof summary.round_period_s === 'number' && summary.round_period_s > 0 ? summary.round_period_s : 0.1;
  return {
    kind: raw.kind,
    summary,
    anchors,
    drones,
    ranges,
    begin,
    end,
    rangeWindow: Math.min(2, Math.max(0.02, round)),
    evaluationWindow: Array.isArray(summary.evaluation_window_s) ? summary.evaluation_window_s : null,
  };
}

// The part of the arena the run used: every anchor and every true sample, padded, on 0.5 m steps.
export function arenaBounds(model) {
  const min = [Infinity, Infinity, 0];
  const max = [-Infinity, -Infinity, 0.5];
  const add = (p) => {
    for (let k = 0; k < 3; ++k) {
      if (Number.isFinite(p[k])) {
        min[k] = Math.min(min[k], p[k]);
        max[k] = Math.max(max[k], p[k]);
      }
    }
  };
  for (const a of model.anchors) {
    for (const p of [a.announced, a.landed, a.target]) if (p) add(p);
  }
  for (const d of model.drones) {
    for (const s of [d.truth, d.estimate]) {
      if (!s) continue;
      const step = Math.max(1, Math.floor(s.length / 3 / 2000));
      for (let i = 0; i < s.length / 3; i += step) add([s[3 * i], s[3 * i + 1], s[3 * i + 2]]);
    }
  }
  if (!Number.isFinite(min[0])) {
    min[0] = min[1] = -1;
    max[0] = max[1] = 1;
  }
  const pad = 0.5;
  for (let k = 0; k < 2; ++k) {
    min[k] = Math.floor((min[k] - pad) * 2) / 2;
    max[k] = Math.ceil((max[k] + pad) * 2) / 2;
  }
  min[2] = Math.min(0, Math.floor(min[2] * 2) / 2);
  max[2] = Math.ceil((max[2] + 0.3) * 2) / 2;
  return { min, max };
}
