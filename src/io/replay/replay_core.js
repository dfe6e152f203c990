/* wheelleg replay player (issue 23): data decoding, playback, controls, readout and plots.
   Inlined into every replay page by src/io/replay_writer.cpp, with replay_2d.js and/or
   replay_3d.js; the page loads nothing else. Data format: include/wheelleg/io/replay_writer.hpp. */
(function () {
  "use strict";
  var WL = window.WLReplay = window.WLReplay || { views: {}, replays: [] };
  var SVGNS = "http://www.w3.org/2000/svg";
  WL.SVGNS = SVGNS;

  function setAttrs(e, attrs) {
    for (var k in attrs) if (Object.prototype.hasOwnProperty.call(attrs, k)) e.setAttribute(k, attrs[k]);
    return e;
  }
  WL.el = function (tag, attrs, parent, text) {
    var e = setAttrs(document.createElement(tag), attrs || {});
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  };
  WL.sel = function (tag, attrs, parent, text) {
    var e = setAttrs(document.createElementNS(SVGNS, tag), attrs || {});
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  };

  /* ---------------------------------------------------------------- decoding */

  /* Integers from the delta coding: a number is a delta, [n, d] n deltas d, null an empty cell. */
  WL.decode = function (d, rows) {
    var out = new Array(rows), v = 0, k = 0, i, j, e;
    for (i = 0; i < d.length; i++) {
      e = d[i];
      if (e === null) {
        out[k++] = null;
      } else if (typeof e === "number") {
        v += e;
        out[k++] = v;
      } else {
        for (j = 0; j < e[0]; j++) {
          v += e[1];
          out[k++] = v;
        }
      }
    }
    if (k !== rows) throw new Error("replay data: " + k + " cells for " + rows + " rows");
    return out;
  };

  /* The exact text of integer q at `decimals` (what the CSV prints). */
  WL.text = function (q, decimals) {
    if (q === null) return "";
    var s = String(Math.abs(q));
    if (decimals > 0) {
      while (s.length <= decimals) s = "0" + s;
      s = s.slice(0, s.length - decimals) + "." + s.slice(s.length - decimals);
    }
    return (q < 0 ? "-" : "") + s;
  };

  function Table(spec) {
    this.rows = spec.rows;
    this.columns = [];
    this.byName = {};
    this.cache = {};
    for (var i = 0; i < spec.columns.length; i++) {
      var c = spec.columns[i];
      var col = {
        name: c.name, label: c.label, unit: c.unit, decimals: c.decimals, readout: c.readout,
        labels: c.labels || null, q: WL.decode(c.d, spec.rows), scale: Math.pow(10, Math.max(0, c.decimals))
      };
      this.columns.push(col);
      this.byName[c.name] = col;
    }
  }
  /* A number cell (null when empty or absent); a label column gives its label. */
  Table.prototype.value = function (name, i) {
    var col = this.byName[name];
    if (!col) return null;
    var q = col.q[i];
    if (q === null || q === undefined) return null;
    return col.labels ? col.labels[q] : q / col.scale;
  };
  Table.prototype.text = function (col, i) {
    var q = col.q[i];
    if (q === null) return "";
    return col.labels ? col.labels[q] : WL.text(q, col.decimals);
  };
  /* Every value of a number column (NaN for empty cells), cached. */
  Table.prototype.numbers = function (name) {
    if (this.cache[name]) return this.cache[name];
    var col = this.byName[name], out = new Array(this.rows);
    for (var i = 0; i < this.rows; i++) out[i] = col && col.q[i] !== null && !col.labels ? col.q[i] / col.scale : NaN;
    this.cache[name] = out;
    return out;
  };
  WL.Table = Table;

  /* ---------------------------------------------------------------- plots */

  function niceTicks(lo, hi, count) {
    var span = hi - lo;
    if (!(span > 0)) span = Math.abs(hi) || 1;
    var raw = span / count, mag = Math.pow(10, Math.floor(Math.log(raw) / Math.LN10)), f = raw / mag;
    var step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
    var ticks = [];
    for (var v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    var dec = Math.max(0, -Math.floor(Math.log(step) / Math.LN10 + 1e-9));
    return { ticks: ticks, decimals: dec };
  }

  function Plot(rep, spec, parent) {
    var W = 640, H = 168, L = 58, R = 12, T = 22, B = 32;
    this.rep = rep;
    var svg = WL.sel("svg", { "class": "wl-plot", viewBox: "0 0 " + W + " " + H, role: "img" }, parent);
    this.svg = svg;
    var xs = rep.clock, n = rep.n;
    var x0 = xs[0], x1 = xs[n - 1];
    if (!(x1 > x0)) { x0 -= 1; x1 += 1; }
    var y0 = Infinity, y1 = -Infinity, s, i, v, cols = [];
    for (s = 0; s < spec.series.length; s++) {
      var vals = rep.table.numbers(spec.series[s].column);
      cols.push(vals);
      for (i = 0; i < n; i++) if (isFinite(vals[i])) { y0 = Math.min(y0, vals[i]); y1 = Math.max(y1, vals[i]); }
    }
    if (!(y1 >= y0)) { y0 = 0; y1 = 1; }
    if (y1 - y0 < 1e-9) { y0 -= 0.5; y1 += 0.5; }
    var pad = 0.06 * (y1 - y0);
    y0 -= pad; y1 += pad;
    var X = function (x) { return L + (W - L - R) * (x - x0) / (x1 - x0); };
    var Y = function (y) { return T + (H - T - B) * (1 - (y - y0) / (y1 - y0)); };
    this.X = X;
    this.x0 = x0; this.x1 = x1; this.L = L; this.R = R; this.W = W;
    if (spec.band) {
      var b0 = Math.max(x0, spec.band[0]), b1 = Math.min(x1, spec.band[1]);
      if (b1 > b0) {
        WL.sel("rect", { x: X(b0).toFixed(2), y: T, width: (X(b1) - X(b0)).toFixed(2), height: H - T - B, fill: "#e6eef8" }, svg);
        if (spec.band_label) WL.sel("text", { x: (X(b0) + 4).toFixed(1), y: H - B - 4, "class": "wl-band" }, svg, spec.band_label);
      }
    }
    var yt = niceTicks(y0, y1, 4), xt = niceTicks(x0, x1, 6), t;
    for (t = 0; t < yt.ticks.length; t++) {
      var yy = Y(yt.ticks[t]).toFixed(2);
      WL.sel("line", { x1: L, x2: W - R, y1: yy, y2: yy, "class": "wl-grid" }, svg);
      WL.sel("text", { x: L - 5, y: yy, dy: "0.32em", "text-anchor": "end", "class": "wl-tick" }, svg, yt.ticks[t].toFixed(yt.decimals));
    }
    for (t = 0; t < xt.ticks.length; t++) {
      var xx = X(xt.ticks[t]).toFixed(2);
      WL.sel("line", { x1: xx, x2: xx, y1: T, y2: H - B, "class": "wl-grid" }, svg);
      WL.sel("text", { x: xx, y: H - B + 13, "text-anchor": "middle", "class": "wl-tick" }, svg, xt.ticks[t].toFixed(xt.decimals));
    }
    WL.sel("rect", { x: L, y: T, width: W - L - R, height: H - T - B, "class": "wl-frame" }, svg);
    var clockCol = rep.table.byName[rep.data.clock.column];
    WL.sel("text", { x: (L + W - R) / 2, y: H - 4, "text-anchor": "middle", "class": "wl-axis" }, svg,
      clockCol.label + (clockCol.unit ? " (" + clockCol.unit + ")" : ""));
    WL.sel("text", { x: 12, y: (T + H - B) / 2, "text-anchor": "middle", "class": "wl-axis",
      transform: "rotate(-90 12 " + ((T + H - B) / 2) + ")" }, svg, spec.y_label);
    WL.sel("text", { x: L, y: 14, "class": "wl-ptitle" }, svg, spec.title);
    var stride = Math.max(1, Math.ceil(n / 1500)), lx = W - R, idx = [], k;
    for (i = 0; i < n; i += stride) idx.push(i);
    if (idx[idx.length - 1] !== n - 1) idx.push(n - 1);
    for (s = 0; s < spec.series.length; s++) {
      var d = "", pen = false, vs = cols[s];
      for (k = 0; k < idx.length; k++) {
        i = idx[k];
        v = vs[i];
        if (isFinite(v)) {
          d += (pen ? "L" : "M") + X(xs[i]).toFixed(2) + " " + Y(v).toFixed(2);
          pen = true;
        } else {
          pen = false;
        }
      }
      var line = WL.sel("path", { d: d || "M0 0", fill: "none", stroke: spec.series[s].colour, "stroke-width": 1.6, "class": "wl-series" }, svg);
      if (s > 0) line.setAttribute("stroke-dasharray", "7 4");  /* later series dashed, on top: they may coincide */
    }
    for (s = spec.series.length - 1; s >= 0; s--) {
      WL.sel("text", { x: lx, y: 14, "text-anchor": "end", fill: spec.series[s].colour, "class": "wl-legend-text" }, svg,
        spec.series[s].label + (s > 0 ? " (dashed)" : ""));
      lx -= 9 + 6.5 * (spec.series[s].label.length + (s > 0 ? 9 : 0));
    }
    this.cursor = WL.sel("line", { x1: L, x2: L, y1: T, y2: H - B, "class": "wl-cursor" }, svg);
    var seek = function (ev) {
      var box = svg.getBoundingClientRect();
      if (!(box.width > 0)) return;
      var x = (ev.clientX - box.left) * W / box.width;
      var clock = x0 + (x - L) / (W - L - R) * (x1 - x0);
      rep.pause();
      rep.setFrame(rep.frameAt(clock));
    };
    var dragging = false;
    svg.addEventListener("pointerdown", function (ev) { dragging = true; seek(ev); if (svg.setPointerCapture) svg.setPointerCapture(ev.pointerId); });
    svg.addEventListener("pointermove", function (ev) { if (dragging) seek(ev); });
    svg.addEventListener("pointerup", function () { dragging = false; });
  }
  Plot.prototype.update = function (i) {
    var x = this.X(this.rep.clock[i]).toFixed(2);
    this.cursor.setAttribute("x1", x);
    this.cursor.setAttribute("x2", x);
  };

  /* ---------------------------------------------------------------- the replay */

  var SPEEDS = [0.25, 0.5, 1, 2, 4];

  function Replay(root, data) {
    var self = this;
    this.root = root;
    this.data = data;
    this.table = new Table(data.table);
    this.n = data.table.rows;
    this.clock = this.table.numbers(data.clock.column);
    this.frame = -1;
    this.playing = false;
    this.speed = 1;
    this.dir = 1;
    this.t = this.clock[0];
    this.last = null;
    var anchor = root.querySelector("script.wl-data");
    var viewBox = WL.el("div", { "class": "wl-view", "data-kind": data.kind });
    root.insertBefore(viewBox, anchor);
    this.view = new WL.views[data.kind](this, viewBox);

    var ctl = WL.el("div", { "class": "wl-controls" });
    root.insertBefore(ctl, anchor);
    var button = function (label, title, fn) {
      var b = WL.el("button", { type: "button", title: title }, ctl, label);
      b.addEventListener("click", function () { WL.active = self; fn(); });
      return b;
    };
    button("|\u25c0", "first frame (Home)", function () { self.pause(); self.setFrame(0); });
    button("\u25c0", "one frame back (left arrow; Shift: ten)", function () { self.pause(); self.setFrame(self.frame - 1); });
    this.playButton = button("\u25b6 play", "play or pause (space)", function () { self.toggle(); });
    this.playButton.className = "wl-play";
    button("\u25b6", "one frame on (right arrow; Shift: ten)", function () { self.pause(); self.setFrame(self.frame + 1); });
    button("\u25b6|", "last frame (End)", function () { self.pause(); self.setFrame(self.n - 1); });
    this.slider = WL.el("input", { type: "range", min: 0, max: this.n - 1, step: 1, value: 0, "class": "wl-slider",
      "aria-label": "frame" }, ctl);
    this.slider.addEventListener("input", function () { WL.active = self; self.pause(); self.setFrame(parseInt(self.slider.value, 10)); });
    this.frameLabel = WL.el("span", { "class": "wl-frame-label" }, ctl);
    var speed = WL.el("select", { "class": "wl-speed", "aria-label": "speed", title: data.clock.note }, ctl);
    SPEEDS.forEach(function (s) {
      var o = WL.el("option", { value: s }, speed, "\u00d7" + s);
      if (s === 1) o.selected = true;
    });
    speed.addEventListener("change", function () { self.speed = parseFloat(speed.value); });
    if (this.view.modes && this.view.modes.length > 1) {
      var mode = WL.el("select", { "class": "wl-mode", "aria-label": "view" }, ctl);
      this.view.modes.forEach(function (m) { WL.el("option", { value: m }, mode, "view: " + m); });
      mode.addEventListener("change", function () { self.view.setMode(mode.value); self.view.show(self.frame); });
    }

    var legendItems = this.view.legend ? this.view.legend() : [];
    if (legendItems.length) {
      var legend = WL.el("ul", { "class": "wl-legend" });
      root.insertBefore(legend, anchor);
      legendItems.forEach(function (it) {
        var li = WL.el("li", {}, legend);
        WL.el("span", { "class": "wl-swatch wl-swatch-" + it.kind, style: "background:" + it.colour + (it.dash ? ";opacity:0.6" : "") }, li);
        li.appendChild(document.createTextNode(it.label));
      });
    }

    this.plots = [];
    if (data.plots.length) {
      var plots = WL.el("div", { "class": "wl-plots" });
      root.insertBefore(plots, anchor);
      data.plots.forEach(function (p) { self.plots.push(new Plot(self, p, plots)); });
    }

    var readout = WL.el("div", { "class": "wl-readout" });
    root.insertBefore(readout, anchor);
    this.cells = [];
    var row = function (key, attr, label) {
      var cell = WL.el("div", { "class": "wl-cell" }, readout);
      cell.setAttribute(attr, key);
      WL.el("span", { "class": "wl-k" }, cell, label);
      return WL.el("span", { "class": "wl-v" }, cell);
    };
    this.frameCell = row("frame", "data-column", "frame (of 0 to " + (this.n - 1) + ")");
    var extras = this.view.readoutRows ? this.view.readoutRows() : [];
    this.extras = extras.map(function (x) { return { spec: x, td: row(x.name, "data-markers", x.label) }; });
    this.table.columns.forEach(function (c) {
      if (c.readout) self.cells.push({ col: c, td: row(c.name, "data-column", c.label + (c.unit ? ", " + c.unit : "")) });
    });

    root.addEventListener("keydown", function (ev) { self.key(ev); });
    root.addEventListener("pointerdown", function () { WL.active = self; });
    root.addEventListener("focusin", function () { WL.active = self; });
    this.setFrame(data.start_frame || 0);
  }

  Replay.prototype.frameAt = function (t) {
    var lo = 0, hi = this.n - 1, c = this.clock;
    if (!(t >= c[0])) return 0;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (c[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  };

  Replay.prototype.setFrame = function (i, fromClock) {
    i = Math.max(0, Math.min(this.n - 1, i | 0));
    if (!fromClock) this.t = this.clock[i];
    if (i === this.frame) return;
    this.frame = i;
    this.view.show(i);
    this.slider.value = i;
    this.frameLabel.textContent = i + " / " + (this.n - 1);
    this.root.setAttribute("data-frame", i);
    this.frameCell.textContent = String(i);
    for (var k = 0; k < this.cells.length; k++) this.cells[k].td.textContent = this.table.text(this.cells[k].col, i);
    for (k = 0; k < this.extras.length; k++) {
      var x = this.extras[k], td = x.td;
      td.textContent = "";
      var colour = x.spec.colour(i);
      if (colour) WL.el("span", { "class": "wl-swatch wl-swatch-dot", style: "background:" + colour }, td);
      td.appendChild(document.createTextNode(x.spec.text(i)));
    }
    for (k = 0; k < this.plots.length; k++) this.plots[k].update(i);
  };

  Replay.prototype.play = function () {
    if (this.playing || this.n < 2) return;
    if (!this.data.pingpong && this.frame >= this.n - 1) this.setFrame(0);
    this.playing = true;
    this.last = null;
    this.playButton.textContent = "\u2759\u2759 pause";
    this.root.setAttribute("data-playing", "1");
    var self = this;
    window.requestAnimationFrame(function (ts) { self.tick(ts); });
  };
  Replay.prototype.pause = function () {
    if (!this.playing) return;
    this.playing = false;
    this.playButton.textContent = "\u25b6 play";
    this.root.removeAttribute("data-playing");
  };
  Replay.prototype.toggle = function () { if (this.playing) this.pause(); else this.play(); };
  Replay.prototype.tick = function (ts) {
    if (!this.playing) return;
    if (this.last !== null) {
      var dt = Math.min(0.1, Math.max(0, (ts - this.last) / 1000));
      var lo = this.clock[0], hi = this.clock[this.n - 1];
      this.t += this.dir * dt * this.speed * this.data.clock.per_second;
      if (this.t >= hi) {
        if (this.data.pingpong && hi > lo) {
          this.t = Math.max(lo, 2 * hi - this.t);
          this.dir = -1;
        } else {
          this.t = hi;
          this.setFrame(this.n - 1, true);
          this.pause();
          return;
        }
      } else if (this.t <= lo && this.dir < 0) {
        this.t = Math.min(hi, 2 * lo - this.t);
        this.dir = 1;
      }
      this.setFrame(this.frameAt(this.t), true);
    }
    this.last = ts;
    var self = this;
    window.requestAnimationFrame(function (x) { self.tick(x); });
  };

  Replay.prototype.key = function (ev) {
    var tag = ev.target && ev.target.tagName;
    var k = ev.key;
    if (k === " " || k === "Spacebar") {
      if (tag === "BUTTON" || tag === "SELECT") return;
      ev.preventDefault();
      this.toggle();
    } else if (k === "ArrowRight" || k === "ArrowLeft") {
      if (tag === "INPUT" || tag === "SELECT") return;  // the slider steps itself
      ev.preventDefault();
      this.pause();
      this.setFrame(this.frame + (k === "ArrowRight" ? 1 : -1) * (ev.shiftKey ? 10 : 1));
    } else if (k === "Home" || k === "End") {
      if (tag === "SELECT") return;
      ev.preventDefault();
      this.pause();
      this.setFrame(k === "Home" ? 0 : this.n - 1);
    }
  };

  /* ---------------------------------------------------------------- the page */

  WL.applyHash = function () {
    var h = (window.location.hash || "").replace(/^#/, "");
    if (!h) return;
    var params = {};
    h.split("&").forEach(function (kv) {
      var p = kv.indexOf("=");
      if (p > 0) params[decodeURIComponent(kv.slice(0, p))] = decodeURIComponent(kv.slice(p + 1));
    });
    WL.replays.forEach(function (r) {
      if (params.frame !== undefined) {
        var f = parseInt(params.frame, 10);
        if (isFinite(f)) { r.pause(); r.setFrame(f); }
      } else if (params.t !== undefined) {
        var t = parseFloat(params.t);
        if (isFinite(t)) { r.pause(); r.setFrame(r.frameAt(t)); }
      }
      if (params.play !== undefined) r.play();
    });
  };

  WL.start = function () {
    var roots = document.querySelectorAll(".wl-replay");
    for (var i = 0; i < roots.length; i++) {
      var root = roots[i], node = root.querySelector("script.wl-data");
      if (!node) continue;
      var data = JSON.parse(node.textContent);
      WL.replays.push(new Replay(root, data));
    }
    WL.applyHash();
    window.addEventListener("hashchange", WL.applyHash);
    window.addEventListener("resize", function () {
      WL.replays.forEach(function (r) { if (r.view.resize) r.view.resize(); r.view.show(r.frame); });
    });
    document.addEventListener("keydown", function (ev) {
      if (ev.target !== document.body && ev.target !== document.documentElement) return;
      var r = WL.active || WL.replays[0];
      if (r) r.key(ev);
    });
  };
})();
