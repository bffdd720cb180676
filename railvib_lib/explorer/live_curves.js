// The explorer's live curves, drawn in the browser (railvib_lib/explorer/live_curves.py).
//
// The kernel sends, once, a PNG of the static layer (axes, ticks, legends, the paper's grey
// curves: matplotlib's) and the panels' pixel boxes and log limits; then, per change, the live
// curves as one float32 buffer and a little JSON (markers, estimate lines, which are shown).
// This module draws the PNG and the curves on one canvas. The state is the widget's own, so a
// saved notebook reopens with its curves drawn, with or without a kernel.

function f32(view) {
  if (!view || view.byteLength === 0) return new Float32Array(0);
  return new Float32Array(view.buffer.slice(view.byteOffset, view.byteOffset + view.byteLength));
}

function f16(view) {  // IEEE half precision, as numpy's float16
  if (!view || view.byteLength === 0) return new Float32Array(0);
  const h = new Uint16Array(view.buffer.slice(view.byteOffset, view.byteOffset + view.byteLength));
  const out = new Float32Array(h.length);
  for (let i = 0; i < h.length; i++) {
    const sign = h[i] & 0x8000 ? -1 : 1, e = (h[i] >> 10) & 0x1f, m = h[i] & 0x3ff;
    out[i] = e === 0 ? sign * m * 2 ** -24
      : e === 31 ? (m ? NaN : sign * Infinity) : sign * (1 + m / 1024) * 2 ** (e - 15);
  }
  return out;
}

function render({ model, el, host }) {
  el.classList.add("railvib-curves");
  const canvas = document.createElement("canvas");
  canvas.setAttribute("aria-label", "the explorer's curves");
  canvas.style.display = "block";
  el.appendChild(canvas);
  const ctx = canvas.getContext("2d");
  let background = null, backgroundView = null, queued = false, drawn = 0;
  const grids = {};

  function grid(name) {
    const view = model.get(name);
    if (!grids[name] || grids[name].view !== view) grids[name] = { view, data: f32(view) };
    return grids[name].data;
  }

  function transform(panel) {
    const lx0 = Math.log10(panel.xlim[0]), lx1 = Math.log10(panel.xlim[1]);
    const ly0 = Math.log10(panel.ylim[0]), ly1 = Math.log10(panel.ylim[1]);
    const sx = (panel.right - panel.left) / (lx1 - lx0);
    const sy = (panel.bottom - panel.top) / (ly1 - ly0);
    return {
      x: (v) => panel.left + (Math.log10(v) - lx0) * sx,
      y: (v) => panel.bottom - (Math.log10(v) - ly0) * sy,
    };
  }

  function stroke(style) {
    ctx.strokeStyle = style.colour;
    ctx.fillStyle = style.colour;
    ctx.lineWidth = style.width;
    ctx.setLineDash(style.dash);
  }

  function draw() {
    queued = false;
    const frame = model.get("frame");
    paint(frame, f32(model.get("ydata")), 0);
    if (frame) el.dataset.kernelFrame = String(frame.count);  // read by the tests
  }

  function paint(frame, y, offset) {  // one frame: its curves from y[offset...], dots, lines
    const start = performance.now();
    const geometry = model.get("geometry");
    if (!geometry || !geometry.panels || !frame || !frame.series) return;
    const ratio = window.devicePixelRatio || 1;
    const width = Math.round(geometry.width), height = Math.round(geometry.height);
    if (canvas.width !== Math.round(width * ratio) || canvas.height !== Math.round(height * ratio)) {
      canvas.width = Math.round(width * ratio);
      canvas.height = Math.round(height * ratio);
      canvas.style.width = `${width}px`;
      canvas.style.height = `${height}px`;
    }
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.clearRect(0, 0, width, height);
    if (background) ctx.drawImage(background, 0, 0, width, height);
    for (const s of frame.series) {  // the curves, in the order of the buffer
      const style = geometry.styles[s.name], panel = geometry.panels[style.panel];
      const x = grid(s.grid), n = x.length;
      if (s.visible) {
        const t = transform(panel);
        ctx.save();
        ctx.beginPath();
        ctx.rect(panel.left, panel.top, panel.right - panel.left, panel.bottom - panel.top);
        ctx.clip();
        stroke(style);
        ctx.beginPath();
        let pen = false;
        for (let i = 0; i < n; i++) {
          const v = y[offset + i];
          if (!(v > 0) || !Number.isFinite(v)) { pen = false; continue; }
          const px = t.x(x[i]), py = t.y(v);
          if (pen) ctx.lineTo(px, py); else { ctx.moveTo(px, py); pen = true; }
        }
        ctx.stroke();
        ctx.restore();
      }
      offset += n;
    }
    for (const v of frame.vlines) {  // the estimates: vertical lines over a panel's height
      const style = geometry.styles[v.name], panel = geometry.panels[style.panel];
      if (!(v.x > panel.xlim[0] && v.x < panel.xlim[1])) continue;
      const px = transform(panel).x(v.x);
      stroke(style);
      ctx.beginPath();
      ctx.moveTo(px, panel.top);
      ctx.lineTo(px, panel.bottom);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    for (const m of frame.markers) {  // the peaks' dots
      const style = geometry.styles[m.name], panel = geometry.panels[style.panel];
      if (!(m.x > 0 && m.y > 0)) continue;
      const t = transform(panel);
      ctx.save();  // clipped to its panel, as matplotlib clips it
      ctx.beginPath();
      ctx.rect(panel.left, panel.top, panel.right - panel.left, panel.bottom - panel.top);
      ctx.clip();
      ctx.fillStyle = m.colour;
      ctx.beginPath();
      ctx.arc(t.x(m.x), t.y(m.y), 4.9, 0, 2 * Math.PI);
      ctx.fill();
      ctx.restore();
    }
    drawn += 1;
    el.dataset.frame = String(drawn);
    el.dataset.drawMs = (performance.now() - start).toFixed(2);  // read by the benchmark
  }

  function schedule() {  // one draw per message, however many of its traits changed
    if (!queued) { queued = true; queueMicrotask(draw); }
  }

  async function loadBackground() {
    const view = model.get("background");
    if (view === backgroundView) return;
    backgroundView = view;
    if (!view || view.byteLength === 0) { background = null; schedule(); return; }
    const bitmap = await createImageBitmap(new Blob([view], { type: "image/png" }));
    if (view === backgroundView) { background = bitmap; schedule(); }
  }

  // The pad slider's next values, drawn before the kernel answers (LiveCurves.show_ahead):
  // the kernel sends them after each frame; a key press that lands on one draws it at once.
  let aheadData = null, aheadView = null, validFrom = 0, readout = null;
  function decodeAhead() {  // once per message, before the key press that needs it
    if (aheadView !== model.get("ahead_ydata")) {
      aheadView = model.get("ahead_ydata");
      aheadData = f16(aheadView);
    }
    const ahead = model.get("ahead");
    if (ahead) el.dataset.ahead = String(ahead.frame);  // read by the tests
  }
  function predict(value) {
    const ahead = model.get("ahead");
    if (!ahead || !ahead.entries || ahead.frame < validFrom) return;
    const hit = ahead.entries.find((e) => Math.abs(e.value / value - 1) < 1e-6);
    if (!hit) return;
    decodeAhead();
    paint(hit, aheadData, hit.offset);
    el.dataset.predicted = String(Number(el.dataset.predicted || 0) + 1);
    if (readout && hit.readout) readout.set("value", hit.readout);  // shown now; the kernel's follows
  }
  const refs = model.get("controls") || {};
  if (host && host.getModel) {
    for (const [name, ref] of Object.entries(refs)) {
      host.getModel(ref).then((control) => {
        if (name === "readout") { readout = control; return; }
        control.on("change:value", () => {
          if (name === "pad_stiffness") predict(control.get("value"));
          // another control moved: what was sent ahead no longer holds until the kernel answers
          else validFrom = (model.get("frame").count || 0) + 1;
        });
      }).catch(() => {});  // a saved notebook without its controls: no prediction
    }
  }

  const events = ["change:ydata", "change:frame", "change:geometry"];
  model.on("change:background", loadBackground);
  model.on("change:ahead_ydata", decodeAhead);
  model.on("change:ahead", decodeAhead);
  decodeAhead();
  for (const e of events) model.on(e, schedule);
  loadBackground();
  schedule();
  return () => {
    model.off("change:background", loadBackground);
    model.off("change:ahead_ydata", decodeAhead);
    model.off("change:ahead", decodeAhead);
    for (const e of events) model.off(e, schedule);
  };
}

export default { render };
