// limitsurf viewer: a small WebGL2 renderer of our own (no third-party code), with the
// CPU renderer's lighting and colour map (crates/limitsurf-render/src/shade.rs and
// colormap.rs), an orbit camera, and the page's controls. The data is the JSON in
// #limitsurf-data (crates/limitsurf-render/src/viewer/mod.rs writes it).
//
// For tests and scripts: window.RENDERED turns true after the first frame, window.FRAMES
// counts frames, window.viewerState() returns the method, toggles and camera. The URL
// hash may preset the state: #method=uniform&edges=1&deviation=1&cage=1&view=top&ev=1.
'use strict';
(() => {
  const data = JSON.parse(document.getElementById('limitsurf-data').textContent);
  const canvas = document.getElementById('view');
  const $ = (id) => document.getElementById(id);
  window.RENDERED = false;
  window.FRAMES = 0;

  const gl = canvas.getContext('webgl2', { antialias: true, preserveDrawingBuffer: true });
  if (!gl) {
    $('status').textContent = 'This browser cannot draw the surface: it has no WebGL2.';
    console.error('limitsurf viewer: no WebGL2 context');
    return;
  }

  // ---- data -------------------------------------------------------------------------
  const buffer = (b64) => {
    const s = atob(b64);
    const out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
    return out.buffer;
  };
  const floats = (b64) => new Float32Array(buffer(b64));
  const uints = (b64) => new Uint32Array(buffer(b64));
  const methods = data.methods;
  const commonMax = Math.max(...methods.map((m) => m.scale_max));

  // ---- shaders ----------------------------------------------------------------------
  const SURFACE_VS = `#version 300 es
    layout(location = 0) in vec3 aPos;
    layout(location = 1) in vec3 aNrm;
    layout(location = 2) in float aVal;
    uniform mat4 uView, uProj;
    out vec3 vPos; out vec3 vNrm; out float vVal;
    void main() {
      vec4 p = uView * vec4(aPos, 1.0);
      vPos = p.xyz; vNrm = mat3(uView) * aNrm; vVal = aVal;
      gl_Position = uProj * p;
    }`;
  // shade.rs in camera space: two-sided Lambert from a key and a fill light, a
  // Blinn-Phong highlight; with a colour map more ambient and no highlight.
  const SURFACE_FS = `#version 300 es
    precision highp float;
    in vec3 vPos; in vec3 vNrm; in float vVal;
    uniform bool uFlat, uMapped;
    uniform float uMax;
    uniform vec3 uStops[7];
    uniform vec3 uBase;
    out vec4 outColour;
    vec3 mapped(float t) {
      if (!(t >= 0.0)) return vec3(0.6);
      float x = clamp(t, 0.0, 1.0) * 6.0;
      int i = min(int(floor(x)), 5);
      return mix(uStops[i], uStops[i + 1], x - float(i));
    }
    void main() {
      vec3 n = uFlat ? cross(dFdx(vPos), dFdy(vPos)) : vNrm;
      n = length(n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0);
      vec3 view = normalize(-vPos);
      if (dot(n, view) < 0.0) n = -n;
      vec3 key = normalize(vec3(-0.8, 0.7, 0.7));
      vec3 fill = normalize(vec3(0.6, -0.3, 1.0));
      vec3 lin;
      if (uMapped) {
        vec3 base = pow(mapped(vVal / uMax), vec3(2.2));
        lin = base * (0.55 + 0.45 * max(dot(n, key), 0.0));
      } else {
        float diffuse = 0.16 + 0.64 * max(dot(n, key), 0.0) + 0.22 * max(dot(n, fill), 0.0);
        float specular = 0.18 * pow(max(dot(n, normalize(key + view)), 0.0), 24.0);
        lin = uBase * diffuse + specular;
      }
      outColour = vec4(pow(clamp(lin, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
    }`;
  const LINE_VS = `#version 300 es
    layout(location = 0) in vec3 aPos;
    uniform mat4 uView, uProj;
    void main() { gl_Position = uProj * uView * vec4(aPos, 1.0); }`;
  const LINE_FS = `#version 300 es
    precision mediump float;
    uniform vec4 uColour;
    out vec4 outColour;
    void main() { outColour = uColour; }`;

  function program(vs, fs) {
    const p = gl.createProgram();
    for (const [type, text] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
      const s = gl.createShader(type);
      gl.shaderSource(s, text);
      gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
      gl.attachShader(p, s);
    }
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(p));
    const uniforms = {};
    const count = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS);
    for (let i = 0; i < count; i++) {
      const name = gl.getActiveUniform(p, i).name.replace(/\[0\]$/, '');
      uniforms[name] = gl.getUniformLocation(p, name);
    }
    return { p, u: uniforms };
  }
  const surfaceProgram = program(SURFACE_VS, SURFACE_FS);
  const lineProgram = program(LINE_VS, LINE_FS);

  function arrayBuffer(target, array) {
    const b = gl.createBuffer();
    gl.bindBuffer(target, b);
    gl.bufferData(target, array, gl.STATIC_DRAW);
    return b;
  }
  function attribute(location, buf, size) {
    gl.bindBuffer(gl.ARRAY_BUFFER, buf);
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
  }
  function lines(positions, indices) {
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    attribute(0, arrayBuffer(gl.ARRAY_BUFFER, positions), 3);
    arrayBuffer(gl.ELEMENT_ARRAY_BUFFER, indices);
    gl.bindVertexArray(null);
    return { vao, count: indices.length };
  }

  // Normals averaged from the triangles around each vertex (area-weighted): what a
  // renderer given only the polygons shades with, so that facets show as they would.
  function averagedNormals(P, T, exact) {
    const acc = new Float64Array(P.length);
    for (let t = 0; t < T.length; t += 3) {
      const [a, b, c] = [3 * T[t], 3 * T[t + 1], 3 * T[t + 2]];
      const u = [P[b] - P[a], P[b + 1] - P[a + 1], P[b + 2] - P[a + 2]];
      const v = [P[c] - P[a], P[c + 1] - P[a + 1], P[c + 2] - P[a + 2]];
      const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      for (const i of [a, b, c]) for (let k = 0; k < 3; k++) acc[i + k] += n[k];
    }
    const out = new Float32Array(P.length);
    for (let i = 0; i < P.length; i += 3) {
      const len = Math.hypot(acc[i], acc[i + 1], acc[i + 2]);
      for (let k = 0; k < 3; k++) out[i + k] = len > 0 ? acc[i + k] / len : exact[i + k];
    }
    return out;
  }

  // One method's buffers, made when it is first shown. Triangles are drawn unindexed so
  // that each carries its own deviation value.
  function gpu(m) {
    if (m.gpu) return m.gpu;
    const P = floats(m.positions), N = floats(m.normals), T = uints(m.triangles);
    const D = floats(m.deviation);
    const A = averagedNormals(P, T, N);
    const corners = T.length;
    const pos = new Float32Array(3 * corners), exact = new Float32Array(3 * corners);
    const averaged = new Float32Array(3 * corners), val = new Float32Array(corners);
    for (let c = 0; c < corners; c++) {
      const i = 3 * T[c];
      for (let k = 0; k < 3; k++) {
        pos[3 * c + k] = P[i + k];
        exact[3 * c + k] = N[i + k];
        averaged[3 * c + k] = A[i + k];
      }
      val[c] = D[Math.floor(c / 3)];
    }
    const posBuf = arrayBuffer(gl.ARRAY_BUFFER, pos), valBuf = arrayBuffer(gl.ARRAY_BUFFER, val);
    const surface = (normals) => {
      const vao = gl.createVertexArray();
      gl.bindVertexArray(vao);
      attribute(0, posBuf, 3);
      attribute(1, arrayBuffer(gl.ARRAY_BUFFER, normals), 3);
      attribute(2, valBuf, 1);
      gl.bindVertexArray(null);
      return vao;
    };
    m.gpu = {
      points: P,
      corners,
      exact: surface(exact),
      averaged: surface(averaged),
      edges: lines(P, uints(m.edges)),
    };
    return m.gpu;
  }
  const cage = lines(floats(data.cage.positions), uints(data.cage.edges));
  const cagePoints = floats(data.cage.positions);

  // ---- camera -----------------------------------------------------------------------
  // Orbit about `target`: the eye at `dist` along (cos el sin az, −cos el cos az, sin el),
  // z up, as the CPU renderer's views (three-quarter is az −35°, el 35°).
  const DEG = Math.PI / 180;
  const FOV = data.fov * DEG;
  const cam = { target: [0, 0, 0], dist: 4, az: -35 * DEG, el: 35 * DEG };
  // The surface's bounding sphere is centred on the origin (the unit frame); the cage
  // may reach beyond it.
  let sceneRadius = data.radius;
  for (let i = 0; i < cagePoints.length; i += 3) {
    sceneRadius = Math.max(sceneRadius, Math.hypot(cagePoints[i], cagePoints[i + 1], cagePoints[i + 2]));
  }
  sceneRadius = sceneRadius || 2;

  const add = (a, b, s = 1) => [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => {
    const l = Math.hypot(a[0], a[1], a[2]);
    return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : null;
  };
  function frame() {
    const d = [Math.cos(cam.el) * Math.sin(cam.az), -Math.cos(cam.el) * Math.cos(cam.az), Math.sin(cam.el)];
    const right = [Math.cos(cam.az), Math.sin(cam.az), 0];
    const forward = [-d[0], -d[1], -d[2]];
    return { eye: add(cam.target, d, cam.dist), right, up: cross(right, forward), forward };
  }
  const aspect = () => canvas.clientWidth / Math.max(1, canvas.clientHeight);
  // The part of the canvas right of the control panel, where pictures are centred (a
  // lens shift), when that leaves most of the canvas.
  function freeShare() {
    const panel = $('panel').getBoundingClientRect();
    const share = 1 - panel.right / Math.max(1, canvas.clientWidth);
    return share > 0.55 ? share : 1;
  }
  // The distance at which a sphere of radius r fills the narrower side, 8% margin
  // (camera.rs's framing).
  const framingDistance = (r) => (1.08 * r) / Math.sin(Math.atan(Math.tan(FOV / 2) * Math.min(aspect(), 1)));

  // Camera::fit: from the current direction, move in to the nearest distance at which
  // every vertex of the shown polygonization fits with a 4% margin, aimed at the middle.
  function fit() {
    cam.target = [0, 0, 0];
    cam.dist = framingDistance(sceneRadius);
    const P = gpu(current()).points;
    const f = frame();
    const ty = Math.tan(FOV / 2) * 0.92, tx = ty * aspect() * freeShare();
    let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    const rel = new Float64Array(P.length);
    for (let i = 0; i < P.length; i += 3) {
      const p = [P[i], P[i + 1], P[i + 2]];
      rel[i] = dot(p, f.right);
      rel[i + 1] = dot(p, f.up);
      rel[i + 2] = dot(p, f.forward);
      for (let k = 0; k < 2; k++) {
        lo[k] = Math.min(lo[k], rel[i + k]);
        hi[k] = Math.max(hi[k], rel[i + k]);
      }
    }
    const mx = 0.5 * (lo[0] + hi[0]), my = 0.5 * (lo[1] + hi[1]);
    let d = 1e-6 * sceneRadius;
    for (let i = 0; i < rel.length; i += 3) {
      d = Math.max(d, Math.abs(rel[i] - mx) / tx - rel[i + 2], Math.abs(rel[i + 1] - my) / ty - rel[i + 2]);
    }
    cam.target = add(add([0, 0, 0], f.right, mx), f.up, my);
    cam.dist = d;
  }

  function setDirection(d) {
    cam.el = Math.asin(Math.max(-1, Math.min(1, d[2])));
    cam.az = Math.abs(d[2]) > 0.999999 ? 0 : Math.atan2(d[0], -d[1]);
  }

  const VIEWS = { 'three-quarter': [-35, 35], top: [0, 90], side: [0, 0] };
  function setView(name) {
    const [az, el] = VIEWS[name];
    cam.az = az * DEG;
    cam.el = el * DEG;
    fit();
    evCycle = null;
    update();
  }

  function matrices() {
    const f = frame();
    const { eye, right: r, up: u, forward: fw } = f;
    const view = new Float32Array([
      r[0], u[0], -fw[0], 0, r[1], u[1], -fw[1], 0, r[2], u[2], -fw[2], 0,
      -dot(r, eye), -dot(u, eye), dot(fw, eye), 1,
    ]);
    const toCentre = Math.hypot(eye[0], eye[1], eye[2]);
    const near = Math.max(toCentre - 1.2 * sceneRadius, cam.dist * 0.01);
    const far = toCentre + 1.2 * sceneRadius;
    const t = 1 / Math.tan(FOV / 2);
    const shift = 1 - freeShare();
    const proj = new Float32Array([
      t / aspect(), 0, 0, 0, 0, t, 0, 0, -shift, 0, (far + near) / (near - far), -1,
      0, 0, (2 * far * near) / (near - far), 0,
    ]);
    return { view, proj };
  }

  // ---- state and drawing ------------------------------------------------------------
  const state = { method: 0, edges: false, deviation: false, commonScale: false, cage: false, shading: 'averaged' };
  const current = () => methods[state.method];
  const scaleMax = () => (state.commonScale ? commonMax : current().scale_max);

  function draw() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.round(canvas.clientWidth * dpr), h = Math.round(canvas.clientHeight * dpr);
    if (canvas.width !== w || canvas.height !== h) [canvas.width, canvas.height] = [w, h];
    gl.viewport(0, 0, w, h);
    gl.clearColor(1, 1, 1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LEQUAL);
    const { view, proj } = matrices();
    const g = gpu(current());

    const s = surfaceProgram;
    gl.useProgram(s.p);
    gl.uniformMatrix4fv(s.u.uView, false, view);
    gl.uniformMatrix4fv(s.u.uProj, false, proj);
    gl.uniform1i(s.u.uFlat, state.shading === 'flat' ? 1 : 0);
    gl.uniform1i(s.u.uMapped, state.deviation ? 1 : 0);
    gl.uniform1f(s.u.uMax, scaleMax());
    gl.uniform3fv(s.u.uStops, new Float32Array(data.stops.flat()));
    gl.uniform3fv(s.u.uBase, new Float32Array(data.base.map((c) => Math.pow(c / 255, 2.2))));
    // Pushed back a little so that edges on the surface win the depth test.
    gl.enable(gl.POLYGON_OFFSET_FILL);
    gl.polygonOffset(1, 1);
    gl.bindVertexArray(state.shading === 'exact' ? g.exact : g.averaged);
    gl.drawArrays(gl.TRIANGLES, 0, g.corners);
    gl.disable(gl.POLYGON_OFFSET_FILL);

    gl.useProgram(lineProgram.p);
    gl.uniformMatrix4fv(lineProgram.u.uView, false, view);
    gl.uniformMatrix4fv(lineProgram.u.uProj, false, proj);
    const drawLines = (l, colour) => {
      gl.uniform4fv(lineProgram.u.uColour, colour);
      gl.bindVertexArray(l.vao);
      gl.drawElements(gl.LINES, l.count, gl.UNSIGNED_INT, 0);
    };
    if (state.edges) drawLines(g.edges, [20 / 255, 20 / 255, 30 / 255, 1]);
    if (state.cage) {
      // Faint where the surface hides it, full where it is in front.
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      gl.disable(gl.DEPTH_TEST);
      drawLines(cage, [0.85, 0.33, 0.05, 0.3]);
      gl.enable(gl.DEPTH_TEST);
      gl.disable(gl.BLEND);
      drawLines(cage, [0.85, 0.33, 0.05, 1]);
    }
    gl.bindVertexArray(null);
    window.FRAMES += 1;
    window.RENDERED = true;
  }

  let pending = false;
  function redraw() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      draw();
    });
  }

  // ---- controls ---------------------------------------------------------------------
  const fmt = (x, digits = 3) => (x === null || x === undefined ? 'n/a' : Number(x).toPrecision(digits));
  // colormap.rs's tick labels.
  function tick(x) {
    const a = Math.abs(x);
    if (a !== 0 && (a < 1e-2 || a >= 1e4)) return x.toExponential(2);
    return a >= 100 ? x.toFixed(0) : x.toFixed(2);
  }

  function updateLegend() {
    $('legend').hidden = !state.deviation;
    if (!state.deviation) return;
    $('legend-label').textContent = data.label + (state.commonScale ? ', all methods' : '');
    const stops = data.stops.map((c, i) => `rgb(${c.map((x) => Math.round(x * 255)).join(',')}) ${(i / 6) * 100}%`);
    $('legend-bar').style.background = `linear-gradient(to top, ${stops.join(', ')})`;
    const ticks = $('legend-ticks');
    ticks.textContent = '';
    for (let i = 0; i <= 4; i++) {
      const span = document.createElement('span');
      span.style.bottom = `calc(${i * 25}% - 0.7em)`;
      span.style.transform = 'none';
      span.textContent = tick((scaleMax() * i) / 4);
      ticks.appendChild(span);
    }
  }

  function updateStatus() {
    const m = current();
    const parts = [
      m.name,
      `${m.triangle_count.toLocaleString('en-US')} triangles`,
      `max normal deviation ${fmt(m.max_deviation_deg)}°`,
      `max distance ${fmt(m.max_distance)}`,
    ];
    if (!m.watertight) parts.push('NOT watertight');
    if (evCycle) {
      const ev = data.evs[evCycle.order[evCycle.at]];
      parts.push(`EV ${evCycle.at + 1} of ${data.evs.length} (vertex ${ev.vertex}, valence ${ev.valence})`);
    }
    $('status').textContent = parts.join(' · ');
  }

  function update() {
    document.querySelectorAll('#methods button').forEach((b) => {
      b.setAttribute('aria-checked', String(Number(b.dataset.index) === state.method));
    });
    $('edges').checked = state.edges;
    $('deviation').checked = state.deviation;
    $('common-scale').checked = state.commonScale;
    $('common-scale').disabled = !state.deviation;
    $('cage').checked = state.cage;
    $('shading').value = state.shading;
    updateLegend();
    updateStatus();
    redraw();
  }

  methods.forEach((m, i) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.id = `method-${m.name}`;
    b.dataset.index = String(i);
    b.setAttribute('role', 'radio');
    b.textContent = m.name;
    b.title = `${m.name} (key ${i + 1}): ${m.triangle_count.toLocaleString('en-US')} triangles`;
    b.addEventListener('click', () => {
      state.method = i;
      update();
    });
    $('methods').appendChild(b);
  });
  for (const r of data.refused) {
    const b = document.createElement('button');
    b.type = 'button';
    b.id = `method-${r.name}`;
    b.disabled = true;
    b.textContent = r.name;
    b.title = `refused: ${r.reason}`;
    $('methods').appendChild(b);
  }
  const toggles = { edges: 'edges', deviation: 'deviation', 'common-scale': 'commonScale', cage: 'cage' };
  for (const [id, key] of Object.entries(toggles)) {
    $(id).addEventListener('change', (e) => {
      state[key] = e.target.checked;
      update();
    });
  }
  $('shading').addEventListener('change', (e) => {
    state.shading = e.target.value;
    update();
  });
  for (const name of Object.keys(VIEWS)) $(`view-${name}`).addEventListener('click', () => setView(name));

  // ---- extraordinary vertices -------------------------------------------------------
  // The first press frames the EV nearest the point looked at; each further press the
  // next one in that order. Moving the camera by hand starts over.
  let evCycle = null;
  function frameEv(index) {
    const ev = data.evs[index];
    // camera.rs's close-up: along the limit normal tilted 30° towards −y.
    const n = unit(ev.direction) || [0, 0, 1];
    const side = unit(cross(n, [1, 0, 0])) || unit(cross(n, [0, 1, 0])) || [0, 1, 0];
    setDirection(add(n.map((x) => x * Math.cos(30 * DEG)), side, -Math.sin(30 * DEG)));
    cam.target = ev.target.slice();
    cam.dist = framingDistance(ev.radius);
  }
  function nextEv() {
    if (data.evs.length === 0) return;
    if (evCycle === null) {
      const at = cam.target;
      const d = (ev) => Math.hypot(ev.target[0] - at[0], ev.target[1] - at[1], ev.target[2] - at[2]);
      const order = data.evs.map((_, i) => i).sort((a, b) => d(data.evs[a]) - d(data.evs[b]));
      evCycle = { order, at: 0 };
    } else {
      evCycle.at = (evCycle.at + 1) % evCycle.order.length;
    }
    frameEv(evCycle.order[evCycle.at]);
    update();
  }
  if (data.evs.length === 0) {
    $('frame-ev').disabled = true;
    $('frame-ev').textContent = 'no extraordinary vertex';
  }
  $('frame-ev').addEventListener('click', nextEv);

  // ---- mouse and keys ---------------------------------------------------------------
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, pan: e.button === 2 || e.button === 1 || e.shiftKey };
    canvas.setPointerCapture(e.pointerId);
    canvas.classList.add('dragging');
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    [drag.x, drag.y] = [e.clientX, e.clientY];
    if (drag.pan) {
      const perPixel = (2 * cam.dist * Math.tan(FOV / 2)) / Math.max(1, canvas.clientHeight);
      const f = frame();
      cam.target = add(add(cam.target, f.right, -dx * perPixel), f.up, dy * perPixel);
    } else {
      cam.az -= dx * 0.008;
      cam.el = Math.max(-Math.PI / 2, Math.min(Math.PI / 2, cam.el + dy * 0.008));
    }
    evCycle = null;
    updateStatus();
    redraw();
  });
  const endDrag = () => {
    drag = null;
    canvas.classList.remove('dragging');
  };
  canvas.addEventListener('pointerup', endDrag);
  canvas.addEventListener('pointercancel', endDrag);
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  canvas.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      const lines = e.deltaMode === 1 ? 33 : e.deltaMode === 2 ? 400 : 1;
      cam.dist *= Math.exp(Math.max(-300, Math.min(300, e.deltaY * lines)) * 0.0015);
      redraw();
    },
    { passive: false },
  );
  window.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey || e.target instanceof HTMLSelectElement) return;
    const k = e.key.toLowerCase();
    const n = Number(e.key);
    if (n >= 1 && n <= methods.length) state.method = n - 1;
    else if (k === 'e') state.edges = !state.edges;
    else if (k === 'd') state.deviation = !state.deviation;
    else if (k === 'c') state.cage = !state.cage;
    else if (k === 'v') return nextEv();
    else if (k === 'r') return setView('three-quarter');
    else return;
    update();
  });
  new ResizeObserver(redraw).observe(canvas);

  window.viewerState = () => ({
    method: current().name,
    edges: state.edges,
    deviation: state.deviation,
    cage: state.cage,
    shading: state.shading,
    target: cam.target.slice(),
    dist: cam.dist,
    az: cam.az,
    el: cam.el,
    ev: evCycle ? data.evs[evCycle.order[evCycle.at]].vertex : null,
  });

  // ---- start: the URL hash's presets, else `exact` from three-quarter -----------------
  const hash = new URLSearchParams(location.hash.slice(1));
  const named = methods.findIndex((m) => m.name === (hash.get('method') || 'exact'));
  state.method = Math.max(0, named);
  state.edges = hash.get('edges') === '1';
  state.deviation = hash.get('deviation') === '1';
  state.commonScale = hash.get('scale') === 'common';
  state.cage = hash.get('cage') === '1';
  if (['averaged', 'exact', 'flat'].includes(hash.get('shading'))) state.shading = hash.get('shading');
  setView(VIEWS[hash.get('view')] ? hash.get('view') : 'three-quarter');
  const presses = Math.min(Number(hash.get('ev')) || 0, data.evs.length);
  for (let i = 0; i < presses; i++) nextEv();
})();
