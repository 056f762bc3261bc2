// draws the report's data (the JSON of #report-data) into #report: plots with uPlot, tables, heat
// maps, stick figures. Every plot's element gets data-drawn="true" once uPlot has drawn it, every
// stick figure's canvas the frame it shows in data-frame and the recorded points drawn in it in
// data-recorded.
(function () {
  "use strict";
  const doc = JSON.parse(document.getElementById("report-data").textContent);
  const palette = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf"];

  function el(tag, className, text) {
    const e = document.createElement(tag);
    if (className) e.className = className;
    if (text !== undefined) e.textContent = text;
    return e;
  }

  // vertical marks at the events, labelled at the top; a recording's in red, dotted, labelled below
  function eventsPlugin(events) {
    return {
      hooks: {
        draw: [u => {
          const ctx = u.ctx;
          ctx.save();
          ctx.font = Math.round(10 * devicePixelRatio) + "px sans-serif";
          ctx.textAlign = "left";
          for (const e of events) {
            const x = Math.round(u.valToPos(e.t, "x", true));
            if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
            ctx.strokeStyle = ctx.fillStyle = e.recorded ? "#d62728" : "#555";
            ctx.setLineDash(e.recorded ? [2, 3] : [4, 3]);
            ctx.beginPath();
            ctx.moveTo(x, u.bbox.top);
            ctx.lineTo(x, u.bbox.top + u.bbox.height);
            ctx.stroke();
            ctx.fillText(e.label, x + 3, u.bbox.top + (e.recorded ? 24 : 12) * devicePixelRatio);
          }
          ctx.restore();
        }],
      },
    };
  }

  function plot(item, box) {
    // a recording is drawn dashed in black under the simulations' colours
    const series = [{ label: item.x_label }].concat(item.series.map((s, i) => ({
      label: s.label,
      stroke: s.label === "recorded" ? "#222" : palette[i % palette.length],
      dash: s.label === "recorded" ? [6, 4] : undefined,
      width: 1.5,
      spanGaps: false,
    })));
    const opts = {
      title: item.title,
      width: item.series.length > 3 ? 620 : 460,
      height: 240,
      series: series,
      scales: { x: { time: false }, y: item.log_y ? { distr: 3 } : {} },
      axes: [{ label: item.x_label }, { label: item.y_label, size: 60 }],
      legend: { live: true },
      plugins: [eventsPlugin(item.events || [])],
      hooks: { draw: [() => { box.dataset.drawn = "true"; }] },
    };
    box.classList.add("plot");
    const data = [item.x].concat(item.series.map(s => s.y));
    new uPlot(opts, data, box);
  }

  function cellText(v) {
    if (v === null || v === undefined) return "-";
    return typeof v === "number" ? String(v) : String(v);
  }

  function table(item, box) {
    if (item.title) box.appendChild(el("h3", "", item.title));
    const t = el("table");
    const head = el("tr");
    for (const c of item.columns) head.appendChild(el("th", "", c));
    t.appendChild(head);
    for (const row of item.rows) {
      const tr = el("tr");
      for (const v of row) tr.appendChild(el("td", typeof v === "number" ? "number" : "", cellText(v)));
      t.appendChild(tr);
    }
    box.appendChild(t);
  }

  function heatmap(item, box) {
    box.appendChild(el("h3", "", item.title + (item.unit ? " (" + item.unit + ")" : "")));
    let max = 0;
    for (const row of item.values) for (const v of row) if (v !== null && v > max) max = v;
    const t = el("table", "heatmap");
    const head = el("tr");
    head.appendChild(el("th", "", ""));
    for (const c of item.columns) head.appendChild(el("th", "", c));
    t.appendChild(head);
    item.rows.forEach((r, i) => {
      const tr = el("tr");
      tr.appendChild(el("th", "", r));
      for (const v of item.values[i]) {
        const td = el("td", "number", v === null ? "" : v.toPrecision(2));
        if (v !== null && max > 0) td.style.background = "rgba(214, 39, 40, " + (0.08 + 0.82 * v / max).toFixed(3) + ")";
        tr.appendChild(td);
      }
      t.appendChild(tr);
    });
    box.appendChild(t);
  }

  // the bounds of every point over every frame, so the figure's scale stays fixed
  function bounds(groups) {
    const b = { x0: Infinity, x1: -Infinity, y0: Infinity, y1: -Infinity };
    for (const points of groups) for (const p of points) {
      for (const x of p.x) if (x !== null) { b.x0 = Math.min(b.x0, x); b.x1 = Math.max(b.x1, x); }
      for (const y of p.y) if (y !== null) { b.y0 = Math.min(b.y0, y); b.y1 = Math.max(b.y1, y); }
    }
    return b;
  }

  function stick(item, box) {
    box.classList.add("stick");
    box.appendChild(el("h3", "", item.title));
    const canvas = el("canvas");
    const w = 460, h = 360;
    canvas.width = w;
    canvas.height = h;
    box.appendChild(canvas);
    const controls = el("div", "controls");
    const button = el("button", "play", "play");
    const slider = el("input");
    slider.type = "range";
    slider.min = 0;
    slider.max = item.t.length - 1;
    slider.value = 0;
    const label = el("span", "time");
    controls.append(button, slider, label);
    box.appendChild(controls);
    const b = bounds([item.simulated, item.recorded]);
    const span = Math.max(b.x1 - b.x0, b.y1 - b.y0, 1e-6);
    const scale = 0.9 * Math.min(w, h) / span;
    const cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
    const px = x => w / 2 + scale * (x - cx), py = y => h / 2 - scale * (y - cy);
    const ctx = canvas.getContext("2d");

    // the recorded points as dots, those of one chain joined by a dashed line; returns how many
    function drawRecorded(k) {
      ctx.save();
      ctx.strokeStyle = ctx.fillStyle = "#222";
      ctx.lineWidth = 1.5;
      ctx.setLineDash([4, 3]);
      ctx.beginPath();
      let chain = null, drawn = 0;
      for (const p of item.recorded) {
        if (p.x[k] === null || p.y[k] === null) { chain = null; continue; }
        const x = px(p.x[k]), y = py(p.y[k]);
        if (p.chain && p.chain === chain) ctx.lineTo(x, y); else ctx.moveTo(x, y);
        chain = p.chain;
        ctx.fillRect(x - 3, y - 3, 6, 6);
        drawn++;
      }
      ctx.stroke();
      ctx.restore();
      return drawn;
    }

    function draw(k) {
      ctx.clearRect(0, 0, w, h);
      ctx.strokeStyle = "#aaa";
      ctx.beginPath();
      ctx.moveTo(0, py(0));
      ctx.lineTo(w, py(0));
      ctx.stroke();
      ctx.strokeStyle = palette[0];
      ctx.lineWidth = 3;
      ctx.beginPath();
      let chain = null;
      for (const p of item.simulated) {
        if (p.x[k] === null || p.y[k] === null) { chain = null; continue; }
        if (p.chain !== chain) ctx.moveTo(px(p.x[k]), py(p.y[k])); else ctx.lineTo(px(p.x[k]), py(p.y[k]));
        chain = p.chain;
      }
      ctx.stroke();
      canvas.dataset.recorded = String(drawRecorded(k));
      label.textContent = "t = " + item.t[k].toFixed(3) + " s";
      canvas.dataset.frame = String(k);
    }

    // played at a tenth of real time, from where the slider is, round and round
    let playing = false, last = 0, at = 0;
    function tick(now) {
      if (!playing) return;
      at += (now - last) / 10000;
      last = now;
      const t0 = item.t[0], t1 = item.t[item.t.length - 1];
      let tNow = item.t[Number(slider.value)] + at;
      if (tNow > t1) { tNow = t0; at = 0; slider.value = 0; }
      let k = Number(slider.value);
      while (k + 1 < item.t.length && item.t[k + 1] <= tNow) k++;
      if (k !== Number(slider.value)) { at = tNow - item.t[k]; slider.value = k; }
      draw(k);
      requestAnimationFrame(tick);
    }
    button.addEventListener("click", () => {
      playing = !playing;
      button.textContent = playing ? "pause" : "play";
      if (playing) { last = performance.now(); at = 0; requestAnimationFrame(tick); }
    });
    slider.addEventListener("input", () => { at = 0; draw(Number(slider.value)); });
    draw(0);
  }

  const draw = { plot: plot, table: table, heatmap: heatmap, stick: stick,
    text: (item, box) => { box.appendChild(el("p", "summary-text", item.text)); } };

  const nav = document.getElementById("contents");
  const main = document.getElementById("report");
  for (const s of doc.sections) {
    const a = el("a", "", s.title);
    a.href = "#" + s.id;
    nav.appendChild(a);
    const sec = el("section");
    sec.id = s.id;
    sec.appendChild(el("h2", "", s.title));
    const items = el("div", "items");
    sec.appendChild(items);
    main.appendChild(sec);
    for (const item of s.items) {
      const box = el("div", "item " + item.type);
      items.appendChild(box);
      draw[item.type](item, box);
    }
  }
  document.body.dataset.ready = "true";
})();
