/* wheelleg replay, 2-D view (issue 23): exact arcs and segments as SVG paths (arcs as `A`
   commands written by the C++ outline writer), posed per frame from the table; markers with a
   trail; a view that follows the robot or shows the whole scene. */
(function () {
  "use strict";
  var WL = window.WLReplay;
  var MAX_TRAIL = 4000;  /* trail dots drawn per category (the current marker is always exact) */

  function f2(v) { return (Math.round(v * 100) / 100).toString(); }

  function View2D(rep, box) {
    var self = this, d = rep.data.scene2d, tbl = rep.table, n = rep.n;
    this.rep = rep;
    this.d = d;
    this.box = box;
    this.zoom = 1;
    this.modes = d.follow ? ["follow", "whole"] : ["whole"];
    this.mode = this.modes[0];
    var svg = WL.sel("svg", { "class": "wl-svg", preserveAspectRatio: "xMidYMid meet", role: "img" }, box);
    this.svg = svg;
    this.layers = d.layers.map(function (l) {
      var g = WL.sel("g", { "class": "wl-layer" }, svg);
      var path = WL.sel("path", { d: l.shapes[0], fill: "none", stroke: l.stroke, "stroke-width": l.width,
        "vector-effect": "non-scaling-stroke", "stroke-linejoin": "round", "stroke-linecap": "round" }, g);
      if (l.dash) path.setAttribute("stroke-dasharray", l.dash);
      if (l.dot > 0)
        WL.sel("path", { d: "M0 0h0", stroke: l.stroke, "stroke-width": 2 * l.dot, "stroke-linecap": "round",
          "vector-effect": "non-scaling-stroke" }, g);
      return { spec: l, g: g, path: path, perFrame: l.shapes.length > 1 && l.shapes.length === n, shape: 0 };
    });
    this.markers = d.markers.map(function (m) {
      var codes = WL.decode(m.category, n);
      var xs = tbl.numbers(m.x), ys = tbl.numbers(m.y);
      var count = 0, i;
      for (i = 0; i < n; i++) if (codes[i] !== null && isFinite(xs[i]) && isFinite(ys[i])) count++;
      var step = Math.max(1, Math.ceil(count / MAX_TRAIL));
      var trails = m.categories.map(function (c) {
        var p = m.trail ? WL.sel("path", { fill: "none", stroke: c[1], "stroke-width": m.trail_px, "stroke-linecap": "round",
          "vector-effect": "non-scaling-stroke", "class": "wl-trail" }, svg) : null;
        if (p && !m.current) svg.insertBefore(p, svg.firstChild);  /* a path travelled: beneath the drawing */
        return { frames: [], pieces: [], count: -1, path: p };
      });
      var seen = 0;
      for (i = 0; i < n; i++) {
        if (codes[i] === null || !isFinite(xs[i]) || !isFinite(ys[i])) continue;
        if (seen++ % step) continue;
        trails[codes[i]].frames.push(i);
        trails[codes[i]].pieces.push("M" + f2(xs[i]) + " " + f2(-ys[i]) + "h0");
      }
      var ring = null, dot = null;
      if (m.current) {
        ring = WL.sel("path", { d: "", stroke: "#000", "stroke-width": 12, "stroke-linecap": "round",
          "vector-effect": "non-scaling-stroke" }, svg);
        dot = WL.sel("path", { d: "", stroke: "#fff", "stroke-width": 9, "stroke-linecap": "round",
          "vector-effect": "non-scaling-stroke", "class": "wl-marker" }, svg);
      }
      return { spec: m, codes: codes, xs: xs, ys: ys, trails: trails, ring: ring, dot: dot };
    });
    svg.addEventListener("wheel", function (ev) {
      /* Zoom only once the replay has the focus (a click): otherwise the page scrolls on. */
      if (self.mode !== "follow" || !rep.root.contains(document.activeElement)) return;
      ev.preventDefault();
      self.zoom = Math.max(0.1, Math.min(20, self.zoom * Math.pow(1.0015, -ev.deltaY)));
      self.show(rep.frame);
    }, { passive: false });
    this.lastCentre = null;
    /* The follow view's height comes from the view's size: frame it again when that settles. */
    if (window.ResizeObserver) new window.ResizeObserver(function () { if (rep.frame >= 0) self.camera(rep.frame); }).observe(box);
  }

  View2D.prototype.setMode = function (m) { this.mode = m; };

  View2D.prototype.legend = function () {
    var out = [];
    this.d.layers.forEach(function (l) { if (l.name) out.push({ label: l.name, colour: l.stroke, kind: "line", dash: !!l.dash }); });
    this.d.markers.forEach(function (m) {
      m.categories.forEach(function (c) {
        out.push({ label: m.categories.length > 1 ? m.name + ": " + c[0] : m.name, colour: c[1], kind: m.current ? "dot" : "line" });
      });
    });
    return out;
  };

  View2D.prototype.readoutRows = function () {
    return this.markers.filter(function (m) { return m.spec.current; }).map(function (m) {
      return {
        name: m.spec.name, label: m.spec.name,
        text: function (i) { return m.codes[i] === null ? "none" : m.spec.categories[m.codes[i]][0]; },
        colour: function (i) { return m.codes[i] === null ? null : m.spec.categories[m.codes[i]][1]; }
      };
    });
  };

  /* Frames up to and including i in a sorted list of frames. */
  function countUpTo(frames, i) {
    var lo = 0, hi = frames.length;
    while (lo < hi) {
      var mid = (lo + hi) >> 1;
      if (frames[mid] <= i) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  View2D.prototype.show = function (i) {
    var tbl = this.rep.table, k;
    for (k = 0; k < this.layers.length; k++) {
      var L = this.layers[k], l = L.spec;
      if (l.x) {
        var x = tbl.value(l.x, i), y = tbl.value(l.y, i);
        var a = l.angle ? tbl.value(l.angle, i) : 0;
        if (x === null || y === null || a === null) {
          L.g.setAttribute("display", "none");
          continue;
        }
        var deg = l.angle ? l.angle_offset_deg + l.angle_sign * a : 0;
        L.g.setAttribute("transform", "translate(" + x + " " + (-y) + ") rotate(" + (-deg) + ")");
        L.g.removeAttribute("display");
      }
      if (L.perFrame && L.shape !== i) {
        L.path.setAttribute("d", l.shapes[i]);
        L.shape = i;
      }
    }
    for (k = 0; k < this.markers.length; k++) {
      var M = this.markers[k];
      for (var c = 0; c < M.trails.length; c++) {
        var T = M.trails[c];
        if (!T.path) continue;
        var cnt = countUpTo(T.frames, i);
        if (cnt !== T.count) {
          T.path.setAttribute("d", T.pieces.slice(0, cnt).join(""));
          T.count = cnt;
        }
      }
      var code = M.codes[i];
      if (!M.dot) continue;
      if (code === null || !isFinite(M.xs[i]) || !isFinite(M.ys[i])) {
        M.dot.setAttribute("d", "");
        M.ring.setAttribute("d", "");
      } else {
        var p = "M" + M.xs[i] + " " + (-M.ys[i]) + "h0";
        M.ring.setAttribute("d", p);
        M.dot.setAttribute("d", p);
        M.dot.setAttribute("stroke", M.spec.categories[code][1]);
      }
    }
    this.camera(i);
  };

  View2D.prototype.camera = function (i) {
    var b = this.d.bounds, f = this.d.follow;
    var aspect = this.box.clientWidth > 0 ? this.box.clientHeight / this.box.clientWidth : 9 / 16;
    if (this.mode === "follow" && f) {
      var x = this.rep.table.value(f.x, i), y = this.rep.table.value(f.y, i);
      if (x === null || y === null) {
        if (!this.lastCentre) { this.svg.setAttribute("viewBox", b.join(" ")); return; }
        x = this.lastCentre[0];
        y = this.lastCentre[1];
      }
      this.lastCentre = [x, y];
      var w = f.width / this.zoom, h = w * aspect;
      var cx = x + f.dx, cy = -(y + f.dy);
      this.svg.setAttribute("viewBox", f2(cx - w / 2) + " " + f2(cy - h / 2) + " " + f2(w) + " " + f2(h));
    } else {
      this.svg.setAttribute("viewBox", b.join(" "));
    }
  };

  WL.views["2d"] = View2D;
})();
