// SPDX-License-Identifier: MIT
// The viewer's data functions (apps/landloc/view/src/data.js) under node's test runner: time
// look-ups, interpolation, the decimation of trails and its draw counts, and what loading does with
// missing values and unsorted ranges.
import test from 'node:test';
import assert from 'node:assert/strict';
import { decimated, indexAt, kTrailPointBudget, loadData, sampleAt, trailCount } from '../../apps/landloc/view/src/data.js';

test('indexAt finds the last sample at or before t', () => {
  const t = new Float64Array([0, 0.5, 1, 1.5]);
  assert.equal(indexAt(t, -0.1), -1);
  assert.equal(indexAt(t, 0), 0);
  assert.equal(indexAt(t, 0.99), 1);
  assert.equal(indexAt(t, 1), 2);
  assert.equal(indexAt(t, 7), 3);
  assert.equal(indexAt(new Float64Array(0), 1), -1);
});

test('sampleAt interpolates between samples and refuses unknown positions', () => {
  const t = new Float64Array([0, 1, 2]);
  const s = new Float32Array([0, 0, 0, 2, 4, 6, NaN, NaN, NaN]);
  const p = [0, 0, 0];
  assert.ok(sampleAt(s, t, 0.5, p));
  assert.deepEqual(p, [1, 2, 3]);
  assert.ok(sampleAt(s, t, 1.5, p));  // the next one is unknown: hold the last
  assert.deepEqual(p, [2, 4, 6]);
  assert.ok(!sampleAt(s, t, 2, p));
  assert.ok(!sampleAt(s, t, -1, p));
  assert.ok(!sampleAt(null, t, 1, p));
});

test('a decimated trail keeps the first and last samples and its count matches trailCount', () => {
  for (const n of [1, 2, 5, 97, 1000]) {
    for (const stride of [1, 2, 3, 7, 50]) {
      const s = new Float32Array(3 * n).map((_, i) => i);
      const d = decimated(s, n, stride);
      const points = d.length / 3;
      assert.equal(points, trailCount(n - 1, n, stride), `n ${n} stride ${stride}`);
      assert.deepEqual(Array.from(d.subarray(0, 3)), [0, 1, 2]);
      assert.deepEqual(Array.from(d.subarray(d.length - 3)), [3 * n - 3, 3 * n - 2, 3 * n - 1]);
      assert.ok(points <= Math.ceil(n / stride) + 1);
      // Counts grow by one point per stride and never pass the buffer.
      let last = 0;
      for (let i = 0; i < n; ++i) {
        const c = trailCount(i, n, stride);
        assert.ok(c >= last && c <= points);
        last = c;
      }
      assert.equal(trailCount(-1, n, stride), 0);
    }
  }
});

test('a decimated trail has no NaN: gaps take the nearest known point', () => {
  const s = new Float32Array([NaN, NaN, NaN, 1, 1, 1, NaN, NaN, NaN, 3, 3, 3]);
  assert.deepEqual(Array.from(decimated(s, 4, 1)), [1, 1, 1, 1, 1, 1, 1, 1, 1, 3, 3, 3]);
  assert.equal(decimated(new Float32Array([NaN, NaN, NaN]), 1, 1), null);
});

function run(mds, samples) {
  const drones = [];
  for (let j = 0; j < mds; ++j) {
    const t = Array.from({ length: samples }, (_, i) => 10 + i * 0.01);
    const truth = t.flatMap((_, i) => [j, i * 0.001, 0.8]);
    const estimate = truth.map((v, i) => (i % 3 === 0 ? v + 0.1 : v));
    drones.push({ name: `MD${j}`, t, truth, estimate, setpoint: truth, joined_late: false, evaluation_window_s: [11, 12] });
  }
  return {
    format: 1,
    kind: 'run',
    summary: { system: 'automatic-landing', round_period_s: 0.048, evaluation_window_s: [11, 12] },
    anchors: [{ id: 0, announced: [0, 0, 0], landed: [0.1, 0, 0], target: [0, 0, 0], failed: false }],
    drones,
    ranges: { t: [10.2, 10.1], md: [1, 0], anchor: [0, 0], range: [1, 2], anchor_pos: [0, 0, 0, 0, 0, 0], md_pos: [1, 1, 1, 2, 2, 2] },
  };
}

test('loading keeps every sample, sorts the ranges by time and measures the error', () => {
  const m = loadData(JSON.stringify(run(2, 300)));
  assert.equal(m.drones.length, 2);
  assert.equal(m.drones[0].t.length, 300);
  assert.equal(m.drones[0].stride, 1);
  assert.ok(Math.abs(m.drones[1].error[5] - 0.1) < 1e-6);
  assert.ok(Math.abs(m.begin - 10) < 1e-9 && Math.abs(m.end - 12.99) < 1e-9);
  assert.deepEqual(Array.from(m.ranges.t), [10.1, 10.2]);
  assert.deepEqual(Array.from(m.ranges.md), [0, 1]);
  assert.deepEqual(Array.from(m.ranges.mdPos), [2, 2, 2, 1, 1, 1]);
  assert.ok(Math.abs(m.rangeWindow - 0.048) < 1e-12);
});

test('a large run is decimated on load within the trail budget', () => {
  const mds = 64;
  const samples = 8000;
  const m = loadData(JSON.stringify(run(mds, samples)));
  const points = m.drones.reduce((n, d) => n + d.truthTrail.length / 3 + d.estimateTrail.length / 3, 0);
  assert.ok(m.drones[0].stride > 1);
  assert.ok(points <= kTrailPointBudget + 2 * 2 * mds, `${points} trail points`);
  assert.equal(m.drones[0].t.length, samples);  // the look-ups still use every sample
});

test('loading bad data says what is wrong', () => {
  assert.throws(() => loadData('{'), /not valid JSON/);
  assert.throws(() => loadData('{"format": 2, "drones": []}'), /no drones/);
  const r = run(1, 10);
  r.drones[0].truth.pop();
  assert.throws(() => loadData(JSON.stringify(r)), /truth has/);
});
