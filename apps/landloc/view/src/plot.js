// SPDX-License-Identifier: MIT
// Per-drone localization error ‖estimate − truth‖ over time, a small 2D canvas plot. Each drone's
// series is cut into one bin per pixel column and keeps the bin's maximum (a spike stays visible
// however long the run); the curves are drawn once, the cursor every frame.

function niceStep(range, ticks) {
  const raw = range / ticks;
  const mag = 10 ** Math.floor(Math.log10(raw));
  for (const m of [1, 2, 5, 10]) if (m * mag >= raw) return m * mag;
  return 10 * mag;
}

export class ErrorPlot {
  constructor(canvas, model, colors) {
    this.canvas = canvas;
    this.model = model;
    this.colors = colors;  // CSS colors, one per drone
    this.highlight = -1;
    this.base = document.createElement('canvas');
    this.margin = { left: 38, right: 8, top: 16, bottom: 20 };
    // The y range: the 98th percentile of the errors in the evaluation window (of all, without one),
    // so that the start-up transient or one diverged sample does not flatten the rest.
    const all = [];
    const win = model.evaluationWindow;
    for (const d of model.drones) {
      const step = Math.max(1, Math.floor(d.error.length / 4000));
      for (let i = 0; i < d.error.length; i += step) {
        if (win && (d.t[i] < win[0] || d.t[i] > win[1])) continue;
        if (Number.isFinite(d.error[i])) all.push(d.error[i]);
      }
    }
    all.sort((a, b) => a - b);
    const p98 = all.length ? all[Math.min(all.length - 1, Math.floor(0.98 * all.length))] : 0.1;
    this.yMax = Math.max(0.05, 1.3 * p98);
    this.hasData = model.drones.some((d) => d.error.some(Number.isFinite));
    this.resize();
  }

  resize() {
    const ratio = Math.min(2, window.devicePixelRatio || 1);
    const w = this.canvas.clientWidth || 360;
    const h = this.canvas.clientHeight || 150;
    for (const c of [this.canvas, this.base]) {
      c.width = Math.round(w * ratio);
      c.height = Math.round(h * ratio);
    }
    this.ratio = ratio;
    this.w = w;
    this.h = h;
    this.drawBase();
  }

  x(t) {
    const { left, right } = this.margin;
    const span = Math.max(1e-9, this.model.end - this.model.begin);
    return left + ((t - this.model.begin) / span) * (this.w - left - right);
  }

  y(e) {
    const { top, bottom } = this.margin;
    return top + (1 - Math.min(1, e / this.yMax)) * (this.h - top - bottom);
  }

  drawBase() {
    const ctx = this.base.getContext('2d');
    ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    ctx.clearRect(0, 0, this.w, this.h);
    const { left, right, top, bottom } = this.margin;
    const plotW = this.w - left - right;
    ctx.fillStyle = 'rgba(255,255,255,0.92)';
    ctx.fillRect(0, 0, this.w, this.h);
    const win = this.model.evaluationWindow;
    if (win) {  // the window the metrics (l-RMSE) are computed over
      ctx.fillStyle = 'rgba(80,140,220,0.10)';
      ctx.fillRect(this.x(win[0]), top, this.x(win[1]) - this.x(win[0]), this.h - top - bottom);
    }
    ctx.strokeStyle = '#d5d8de';
    ctx.fillStyle = '#555';
    ctx.font = '10px sans-serif';
    ctx.lineWidth = 1;
    const yStep = niceStep(this.yMax, 3);
    for (let v = 0; v <= this.yMax + 1e-9; v += yStep) {
      const yy = Math.round(this.y(v)) + 0.5;
      ctx.beginPath();
      ctx.moveTo(left, yy);
      ctx.lineTo(this.w - right, yy);
      ctx.stroke();
      ctx.fillText(v < 1 ? `${Math.round(v * 100)} cm` : `${v.toFixed(1)} m`, 2, yy + 3);
    }
    const span = this.model.end - this.model.begin;
    const tStep = niceStep(span, 5);
    for (let v = Math.ceil(this.model.begin / tStep) * tStep; v <= this.model.end + 1e-9; v += tStep) {
      ctx.fillText(`${Math.round(v * 10) / 10}`, this.x(v) - 6, this.h - 6);
    }
    ctx.fillText('error ‖estimate − truth‖ vs t (s)', left, 11);
    if (!this.hasData) {
      ctx.fillText('no estimate and truth to compare', left + 10, top + 30);
      return;
    }
    const bins = Math.max(10, Math.floor(plotW));
    const draw = (d, color, width) => {
      const n = d.t.length;
      const maxima = new Float32Array(bins).fill(NaN);
      for (let i = 0; i < n; ++i) {
        const e = d.error[i];
        if (!Number.isFinite(e)) continue;
        const b = Math.min(bins - 1, Math.max(0, Math.floor(((d.t[i] - this.model.begin) / Math.max(1e-9, span)) * bins)));
        if (!(maxima[b] >= e)) maxima[b] = e;
      }
      ctx.strokeStyle = color;
      ctx.lineWidth = width;
      ctx.beginPath();
      let pen = false;
      for (let b = 0; b < bins; ++b) {
        if (!Number.isFinite(maxima[b])) {
          pen = false;
          continue;
        }
        const xx = left + ((b + 0.5) / bins) * plotW;
        const yy = this.y(maxima[b]);
        if (pen) ctx.lineTo(xx, yy);
        else ctx.moveTo(xx, yy);
        pen = true;
      }
      ctx.stroke();
    };
    ctx.globalAlpha = this.highlight >= 0 ? 0.25 : 0.8;
    this.model.drones.forEach((d, k) => {
      if (k !== this.highlight) draw(d, this.colors[k], 1);
    });
    ctx.globalAlpha = 1;
    if (this.highlight >= 0) draw(this.model.drones[this.highlight], this.colors[this.highlight], 2);
  }

  setHighlight(index) {
    this.highlight = index;
    this.drawBase();
  }

  // The cursor at `time`, and the highlighted (or only) drone's error there.
  draw(time, errorNow) {
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.drawImage(this.base, 0, 0);
    ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    const xx = Math.round(this.x(time)) + 0.5;
    ctx.strokeStyle = '#222';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(xx, this.margin.top);
    ctx.lineTo(xx, this.h - this.margin.bottom);
    ctx.stroke();
    if (Number.isFinite(errorNow)) {
      ctx.fillStyle = '#222';
      ctx.font = '10px sans-serif';
      const text = `${(errorNow * 100).toFixed(1)} cm`;
      ctx.fillText(text, Math.min(xx + 4, this.w - this.margin.right - ctx.measureText(text).width), this.margin.top + 10);
    }
  }
}
