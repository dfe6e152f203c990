/* wheelleg replay, 3-D view (issue 23): the simulated solids (boxes, capsules, spheres,
   ellipsoids, cylinders, planes) in plain WebGL 1, posed per frame from the table, with an
   orbit camera: drag to turn, Shift-drag or right-drag to pan, wheel to zoom (once the replay
   has the focus), double-click to reset. World: mm, z up. No library: the scene needs flat-lit solids only (notes in README). */
(function () {
  "use strict";
  var WL = window.WLReplay;
  var SEG = 20, RING = 8;

  /* ---------------------------------------------------------------- matrices (column-major) */
  function ident() { var m = new Float32Array(16); m[0] = m[5] = m[10] = m[15] = 1; return m; }
  function mul(a, b) {
    var o = new Float32Array(16);
    for (var c = 0; c < 4; c++)
      for (var r = 0; r < 4; r++)
        o[c * 4 + r] = a[r] * b[c * 4] + a[4 + r] * b[c * 4 + 1] + a[8 + r] * b[c * 4 + 2] + a[12 + r] * b[c * 4 + 3];
    return o;
  }
  /* Rigid transform from a position and a unit quaternion (w, x, y, z). */
  function pose(p, q) {
    var w = q[0], x = q[1], y = q[2], z = q[3], n = Math.sqrt(w * w + x * x + y * y + z * z) || 1;
    w /= n; x /= n; y /= n; z /= n;
    var m = new Float32Array(16);
    m[0] = 1 - 2 * (y * y + z * z); m[1] = 2 * (x * y + w * z); m[2] = 2 * (x * z - w * y);
    m[4] = 2 * (x * y - w * z); m[5] = 1 - 2 * (x * x + z * z); m[6] = 2 * (y * z + w * x);
    m[8] = 2 * (x * z + w * y); m[9] = 2 * (y * z - w * x); m[10] = 1 - 2 * (x * x + y * y);
    m[12] = p[0]; m[13] = p[1]; m[14] = p[2]; m[15] = 1;
    return m;
  }
  function perspective(fovy, aspect, near, far) {
    var f = 1 / Math.tan(fovy / 2), m = new Float32Array(16);
    m[0] = f / aspect; m[5] = f; m[10] = (far + near) / (near - far); m[11] = -1; m[14] = 2 * far * near / (near - far);
    return m;
  }
  function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
  function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
  function norm(a) { var l = Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) || 1; return [a[0] / l, a[1] / l, a[2] / l]; }
  function lookAt(eye, target, up) {
    var f = norm(sub(target, eye)), s = norm(cross(f, up)), u = cross(s, f), m = ident();
    m[0] = s[0]; m[4] = s[1]; m[8] = s[2];
    m[1] = u[0]; m[5] = u[1]; m[9] = u[2];
    m[2] = -f[0]; m[6] = -f[1]; m[10] = -f[2];
    m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
    m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    m[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
    return m;
  }

  /* ---------------------------------------------------------------- meshes (pos + normal) */
  function pushV(out, p, nrm) { out.push(p[0], p[1], p[2], nrm[0], nrm[1], nrm[2]); }
  function box(h) {
    var out = [], faces = [[0, 1], [0, -1], [1, 1], [1, -1], [2, 1], [2, -1]];
    faces.forEach(function (f) {
      var a = f[0], s = f[1], b = (a + 1) % 3, c = (a + 2) % 3, nrm = [0, 0, 0];
      nrm[a] = s;
      var corner = function (u, v) { var p = [0, 0, 0]; p[a] = s * h[a]; p[b] = u * h[b]; p[c] = v * h[c]; return p; };
      var q = s > 0 ? [[-1, -1], [1, -1], [1, 1], [-1, 1]] : [[-1, -1], [-1, 1], [1, 1], [1, -1]];
      [0, 1, 2, 0, 2, 3].forEach(function (k) { pushV(out, corner(q[k][0], q[k][1]), nrm); });
    });
    return out;
  }
  /* A solid of revolution about z from a profile of [rho, z, n_rho, n_z]. */
  function revolve(profile) {
    var out = [];
    for (var j = 0; j < SEG; j++) {
      var a0 = 2 * Math.PI * j / SEG, a1 = 2 * Math.PI * (j + 1) / SEG;
      var c0 = Math.cos(a0), s0 = Math.sin(a0), c1 = Math.cos(a1), s1 = Math.sin(a1);
      for (var k = 0; k + 1 < profile.length; k++) {
        var p = profile[k], q = profile[k + 1];
        if (p[0] === q[0] && p[1] === q[1]) continue;
        var v = function (r, c, s) { return [r[0] * c, r[0] * s, r[1]]; };
        var nv = function (r, c, s) { return [r[2] * c, r[2] * s, r[3]]; };
        pushV(out, v(p, c0, s0), nv(p, c0, s0)); pushV(out, v(p, c1, s1), nv(p, c1, s1)); pushV(out, v(q, c1, s1), nv(q, c1, s1));
        pushV(out, v(p, c0, s0), nv(p, c0, s0)); pushV(out, v(q, c1, s1), nv(q, c1, s1)); pushV(out, v(q, c0, s0), nv(q, c0, s0));
      }
    }
    return out;
  }
  function capsule(r, h) {
    var prof = [], k, t;
    for (k = 0; k <= RING; k++) { t = -Math.PI / 2 + (Math.PI / 2) * k / RING; prof.push([r * Math.cos(t), -h + r * Math.sin(t), Math.cos(t), Math.sin(t)]); }
    for (k = 0; k <= RING; k++) { t = (Math.PI / 2) * k / RING; prof.push([r * Math.cos(t), h + r * Math.sin(t), Math.cos(t), Math.sin(t)]); }
    return revolve(prof);
  }
  function cylinder(r, h) {
    return revolve([[0, -h, 0, -1], [r, -h, 0, -1], [r, -h, 1, 0], [r, h, 1, 0], [r, h, 0, 1], [0, h, 0, 1]]);
  }
  function ellipsoid(a) {
    var prof = [];
    for (var k = 0; k <= 2 * RING; k++) {
      var t = -Math.PI / 2 + Math.PI * k / (2 * RING);
      prof.push([Math.cos(t), Math.sin(t), Math.cos(t), Math.sin(t)]);
    }
    var unit = revolve(prof), out = [];
    for (var i = 0; i < unit.length; i += 6) {
      var n = norm([unit[i] / a[0], unit[i + 1] / a[1], unit[i + 2] / a[2]]);
      out.push(unit[i] * a[0], unit[i + 1] * a[1], unit[i + 2] * a[2], n[0], n[1], n[2]);
    }
    return out;
  }
  function plane(hx, hy) {
    var out = [], n = [0, 0, 1];
    [[-1, -1], [1, -1], [1, 1], [-1, -1], [1, 1], [-1, 1]].forEach(function (c) { pushV(out, [c[0] * hx, c[1] * hy, 0], n); });
    return out;
  }

  var VS = "attribute vec3 a_pos; attribute vec3 a_nrm; uniform mat4 u_mvp; uniform mat4 u_model; varying vec3 v_n;" +
    "void main(){ v_n = mat3(u_model[0].xyz, u_model[1].xyz, u_model[2].xyz) * a_nrm; gl_Position = u_mvp * vec4(a_pos, 1.0); }";
  var FS = "precision mediump float; varying vec3 v_n; uniform vec4 u_col; uniform float u_lit;" +
    "void main(){ vec3 n = normalize(v_n); float d = max(dot(n, normalize(vec3(0.35, -0.55, 1.0))), 0.0);" +
    " float e = max(dot(n, normalize(vec3(-0.6, 0.4, 0.3))), 0.0);" +
    " float l = mix(1.0, 0.38 + 0.55 * d + 0.18 * e, u_lit); gl_FragColor = vec4(u_col.rgb * l, u_col.a); }";

  function View3D(rep, box3) {
    var self = this, s = rep.data.scene3d, tbl = rep.table;
    this.rep = rep;
    this.s = s;
    this.box = box3;
    this.modes = s.follow >= 0 ? ["follow", "fixed"] : ["fixed"];
    this.mode = this.modes[0];
    var canvas = WL.el("canvas", { "class": "wl-canvas", width: 640, height: 360 }, box3);
    this.canvas = canvas;
    var opts = { antialias: true, preserveDrawingBuffer: true, alpha: false };
    var gl = null;
    try { gl = canvas.getContext("webgl", opts) || canvas.getContext("experimental-webgl", opts); } catch (e) { gl = null; }
    this.bodies = s.bodies.map(function (b) { return b.columns.map(function (c) { return tbl.numbers(c); }); });
    this.extent = this.sceneExtent();
    this.reset();
    if (!gl) {
      this.gl = null;
      WL.el("p", { "class": "wl-nogl" }, box3, "This browser offers no WebGL: the 3-D view is off; the plots and the readout still follow the replay.");
      return;
    }
    this.gl = gl;
    this.program = this.compile();
    this.meshes = {};
    this.geoms = s.geoms.map(function (g) {
      return { spec: g, mesh: self.mesh(g), local: pose(g.pos, g.quat) };
    });
    this.grid = this.makeGrid();
    var drag = null;
    canvas.addEventListener("contextmenu", function (ev) { ev.preventDefault(); });
    canvas.addEventListener("pointerdown", function (ev) {
      drag = { x: ev.clientX, y: ev.clientY, pan: ev.button === 2 || ev.shiftKey };
      if (canvas.setPointerCapture) canvas.setPointerCapture(ev.pointerId);
    });
    canvas.addEventListener("pointermove", function (ev) {
      if (!drag) return;
      var dx = ev.clientX - drag.x, dy = ev.clientY - drag.y;
      drag.x = ev.clientX;
      drag.y = ev.clientY;
      if (drag.pan) {
        var k = self.dist * 0.0016, az = self.az;
        self.pan[0] += k * dx * Math.sin(az);
        self.pan[1] -= k * dx * Math.cos(az);
        self.pan[2] += k * dy;
      } else {
        self.az -= dx * 0.006;
        self.el = Math.max(-1.45, Math.min(1.45, self.el + dy * 0.006));
      }
      self.requestDraw();
    });
    canvas.addEventListener("pointerup", function () { drag = null; });
    canvas.addEventListener("wheel", function (ev) {
      if (!rep.root.contains(document.activeElement)) return;  /* the page scrolls until the replay is clicked */
      ev.preventDefault();
      self.dist = Math.max(50, Math.min(1e6, self.dist * Math.pow(1.0015, ev.deltaY)));
      self.requestDraw();
    }, { passive: false });
    canvas.addEventListener("dblclick", function () { self.reset(); self.requestDraw(); });
    /* The page's layout settles after the script ran (fonts, the readout): draw again at the
       view's final size, so the picture never is a stretched earlier one. */
    if (window.ResizeObserver) new window.ResizeObserver(function () { self.draw(); }).observe(box3);
  }

  View3D.prototype.setMode = function (m) {
    if (m === "fixed") this.fixedTarget = this.target(this.rep.frame);
    this.mode = m;
  };

  View3D.prototype.legend = function () {
    return (this.s.legend || []).map(function (l) { return { label: l[0], colour: l[1], kind: "dot" }; });
  };

  /* Scene size from the moving bodies' positions over the replay and the static solids. */
  View3D.prototype.sceneExtent = function () {
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity], i, k, b;
    var grow = function (p, r) { for (var a = 0; a < 3; a++) { lo[a] = Math.min(lo[a], p[a] - r); hi[a] = Math.max(hi[a], p[a] + r); } };
    for (b = 0; b < this.bodies.length; b++)
      for (i = 0; i < this.rep.n; i++)
        if (isFinite(this.bodies[b][0][i])) grow([this.bodies[b][0][i], this.bodies[b][1][i], this.bodies[b][2][i]], 0);
    var reach = 0;
    this.s.geoms.forEach(function (g) {
      var r = Math.sqrt(g.pos[0] * g.pos[0] + g.pos[1] * g.pos[1] + g.pos[2] * g.pos[2]) + Math.max(g.size[0], g.size[1], g.size[2]);
      if (g.body >= 0) reach = Math.max(reach, r);
      else if (g.type !== "plane") grow(g.pos, Math.max(g.size[0], g.size[1], g.size[2]));
    });
    if (!(hi[0] >= lo[0])) { lo = [-1000, -1000, 0]; hi = [1000, 1000, 500]; }
    for (k = 0; k < 3; k++) { lo[k] -= reach; hi[k] += reach; }
    return { lo: lo, hi: hi, reach: reach || 500 };
  };

  View3D.prototype.reset = function () {
    this.az = -1.3;
    this.el = 0.28;
    this.dist = 3.4 * this.extent.reach;
    this.pan = [0, 0, 0];
    this.fixedTarget = null;
  };

  View3D.prototype.compile = function () {
    var gl = this.gl;
    var sh = function (type, src) {
      var o = gl.createShader(type);
      gl.shaderSource(o, src);
      gl.compileShader(o);
      if (!gl.getShaderParameter(o, gl.COMPILE_STATUS)) throw new Error("replay shader: " + gl.getShaderInfoLog(o));
      return o;
    };
    var p = gl.createProgram();
    gl.attachShader(p, sh(gl.VERTEX_SHADER, VS));
    gl.attachShader(p, sh(gl.FRAGMENT_SHADER, FS));
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error("replay shader link: " + gl.getProgramInfoLog(p));
    return {
      p: p, pos: gl.getAttribLocation(p, "a_pos"), nrm: gl.getAttribLocation(p, "a_nrm"),
      mvp: gl.getUniformLocation(p, "u_mvp"), model: gl.getUniformLocation(p, "u_model"),
      col: gl.getUniformLocation(p, "u_col"), lit: gl.getUniformLocation(p, "u_lit")
    };
  };

  View3D.prototype.buffer = function (data) {
    var gl = this.gl, b = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(data), gl.STATIC_DRAW);
    return { buf: b, count: data.length / 6 };
  };

  View3D.prototype.mesh = function (g) {
    var z = g.size, e = this.extent, key = g.type + ":" + z.join(",");
    if (g.type === "plane") {
      var hx = z[0] > 0 ? z[0] : Math.max(Math.abs(e.lo[0]), Math.abs(e.hi[0])) + 2000;
      var hy = z[1] > 0 ? z[1] : Math.max(Math.abs(e.lo[1]), Math.abs(e.hi[1])) + 2000;
      key = "plane:" + hx + "," + hy;
      if (!this.meshes[key]) this.meshes[key] = this.buffer(plane(hx, hy));
      return this.meshes[key];
    }
    if (this.meshes[key]) return this.meshes[key];
    var data = g.type === "box" ? box(z) : g.type === "capsule" ? capsule(z[0], z[1]) : g.type === "cylinder" ? cylinder(z[0], z[1])
      : g.type === "sphere" ? ellipsoid([z[0], z[0], z[0]]) : g.type === "ellipsoid" ? ellipsoid(z) : [];
    this.meshes[key] = this.buffer(data);
    return this.meshes[key];
  };

  /* Grid lines every 100 mm on the ground plane (z = 0), over the scene. */
  View3D.prototype.makeGrid = function () {
    var e = this.extent, step = 100, out = [], x, y;
    var x0 = Math.floor((e.lo[0] - 500) / step) * step, x1 = Math.ceil((e.hi[0] + 500) / step) * step;
    var y0 = Math.floor((e.lo[1] - 500) / step) * step, y1 = Math.ceil((e.hi[1] + 500) / step) * step;
    for (x = x0; x <= x1; x += step) out.push(x, y0, 0.5, 0, 0, 1, x, y1, 0.5, 0, 0, 1);
    for (y = y0; y <= y1; y += step) out.push(x0, y, 0.5, 0, 0, 1, x1, y, 0.5, 0, 0, 1);
    var gl = this.gl, b = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(out), gl.STATIC_DRAW);
    return { buf: b, count: out.length / 6 };
  };

  View3D.prototype.bodyPose = function (b, i) {
    var c = this.bodies[b];
    if (!isFinite(c[0][i])) return null;
    return pose([c[0][i], c[1][i], c[2][i]], [c[3][i], c[4][i], c[5][i], c[6][i]]);
  };

  View3D.prototype.target = function (i) {
    var f = this.s.follow, e = this.extent;
    if (this.mode === "fixed" && this.fixedTarget) return this.fixedTarget;
    if (f >= 0 && isFinite(this.bodies[f][0][i])) return [this.bodies[f][0][i], this.bodies[f][1][i], this.bodies[f][2][i]];
    return [(e.lo[0] + e.hi[0]) / 2, (e.lo[1] + e.hi[1]) / 2, (e.lo[2] + e.hi[2]) / 2];
  };

  View3D.prototype.requestDraw = function () {
    var self = this;
    if (this.pending) return;
    this.pending = true;
    window.requestAnimationFrame(function () { self.pending = false; self.draw(); });
  };

  View3D.prototype.show = function (i) { this.frame = i; this.draw(); };

  View3D.prototype.draw = function () {
    var gl = this.gl, P = this.program, i = this.frame;
    if (!gl || i === undefined) return;
    var dpr = window.devicePixelRatio || 1;
    var w = Math.max(1, Math.round((this.box.clientWidth || 640) * dpr)), h = Math.max(1, Math.round((this.box.clientHeight || 360) * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) { this.canvas.width = w; this.canvas.height = h; }
    gl.viewport(0, 0, w, h);
    gl.clearColor(0.97, 0.975, 0.98, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.useProgram(P.p);
    var t = this.target(i);
    t = [t[0] + this.pan[0], t[1] + this.pan[1], t[2] + this.pan[2]];
    var ce = Math.cos(this.el), eye = [t[0] + this.dist * ce * Math.cos(this.az), t[1] + this.dist * ce * Math.sin(this.az),
      t[2] + this.dist * Math.sin(this.el)];
    var vp = mul(perspective(40 * Math.PI / 180, w / h, this.dist / 50, this.dist * 60), lookAt(eye, t, [0, 0, 1]));
    var draw = function (m, model, col, lit, mode) {
      gl.bindBuffer(gl.ARRAY_BUFFER, m.buf);
      gl.enableVertexAttribArray(P.pos);
      gl.vertexAttribPointer(P.pos, 3, gl.FLOAT, false, 24, 0);
      gl.enableVertexAttribArray(P.nrm);
      gl.vertexAttribPointer(P.nrm, 3, gl.FLOAT, false, 24, 12);
      gl.uniformMatrix4fv(P.mvp, false, mul(vp, model));
      gl.uniformMatrix4fv(P.model, false, model);
      gl.uniform4fv(P.col, col);
      gl.uniform1f(P.lit, lit);
      gl.drawArrays(mode, 0, m.count);
    };
    var poses = [], b, k, pass;
    for (b = 0; b < this.bodies.length; b++) poses.push(this.bodyPose(b, i));
    var idm = ident();
    for (pass = 0; pass < 2; pass++) {
      if (pass === 1) { gl.enable(gl.BLEND); gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA); gl.depthMask(false); }
      for (k = 0; k < this.geoms.length; k++) {
        var g = this.geoms[k], a = g.spec.rgba[3];
        if (a <= 0 || (pass === 0) !== (a >= 1) || !g.mesh.count) continue;
        var base = g.spec.body >= 0 ? poses[g.spec.body] : idm;
        if (!base) continue;
        draw(g.mesh, mul(base, g.local), g.spec.rgba, 1, gl.TRIANGLES);
      }
      if (pass === 0) draw(this.grid, idm, [0.72, 0.74, 0.77, 1], 0, gl.LINES);
    }
    gl.disable(gl.BLEND);
    gl.depthMask(true);
  };

  View3D.prototype.resize = function () { this.requestDraw(); };

  WL.views["3d"] = View3D;
})();
