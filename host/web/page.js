// The page's own script (docs/DESIGN.md, "The page"): it unpacks the complex, hands it to the
// slicer (the engine's sequential path compiled to WebAssembly: web/slicer_wasm.cpp), and draws
// each section with WebGL2 as `hyperslice render` draws it (the same camera, the same headlight
// shading). Everything the page knows is on window.hsPage, for the reader's console and the tests.
"use strict";
(function () {
  const $ = (id) => document.getElementById(id);
  const page = { ready: null, error: null };
  window.hsPage = page;
  let resolveReady, rejectReady;
  page.ready = new Promise((ok, no) => { resolveReady = ok; rejectReady = no; });
  page.ready.catch(() => {});

  function fail(message) {
    page.error = message;
    const e = $("error");
    e.textContent = "This page cannot show its manifold: " + message;
    e.hidden = false;
    $("panel").hidden = true;
    rejectReady(new Error(message));
  }

  // FNV-1a over the unpacked bytes: what `hyperslice share` computed over the same bytes.
  function fnv1a(bytes) {
    let h = 0x811c9dc5;
    for (let i = 0; i < bytes.length; ++i) h = Math.imul(h ^ bytes[i], 0x01000193) >>> 0;
    return h >>> 0;
  }

  function fromBase64(text) {
    const s = atob(text.replace(/\s+/g, ""));
    const out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
    return out;
  }

  async function inflate(bytes) {
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }

  // ---- small matrix helpers (column-major, as WebGL takes them) ----
  function perspective(fovy, aspect, near, far) {
    const f = 1 / Math.tan(fovy / 2), nf = 1 / (near - far);
    return [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) * nf, -1, 0, 0, 2 * far * near * nf, 0];
  }
  function lookAt(eye, target, up) {
    const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    const norm = (a) => { const l = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / l, a[1] / l, a[2] / l]; };
    const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const f = norm(sub(target, eye)), s = norm(cross(f, up)), u = cross(s, f);
    return [s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1];
  }

  const VERTEX_SHADER = `#version 300 es
  layout(location = 0) in vec3 position;
  layout(location = 1) in vec3 normal;
  layout(location = 2) in vec4 colour;
  uniform mat4 view;
  uniform mat4 projection;
  out vec3 shade;
  void main() {
    vec4 eye = view * vec4(position, 1.0);
    vec3 n = normalize(mat3(view) * normal);
    // Lambert's cosine law with a headlight, two-sided (|n.l|), plus a little ambient light:
    // the renderer's own shading (render/renderer.cpp).
    float lambert = abs(dot(n, normalize(-eye.xyz)));
    shade = colour.rgb * (0.18 + 0.82 * lambert);
    gl_Position = projection * eye;
  }`;
  const FRAGMENT_SHADER = `#version 300 es
  precision highp float;
  in vec3 shade;
  out vec4 frag;
  void main() { frag = vec4(shade, 1.0); }`;

  // The self-intersection curves: white, drawn a little in front of the surface they lie on
  // (the renderer's depth bias).
  const LINE_VERTEX_SHADER = `#version 300 es
  layout(location = 0) in vec3 position;
  uniform mat4 view;
  uniform mat4 projection;
  void main() {
    gl_Position = projection * (view * vec4(position, 1.0));
    gl_Position.z -= 0.002 * gl_Position.w;
  }`;
  const LINE_FRAGMENT_SHADER = `#version 300 es
  precision highp float;
  out vec4 frag;
  void main() { frag = vec4(1.0); }`;

  function makeProgram(gl, vs, fs) {
    const program = gl.createProgram();
    for (const [kind, src] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
      const s = gl.createShader(kind);
      gl.shaderSource(s, src);
      gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error("a shader does not compile: " + gl.getShaderInfoLog(s));
      gl.attachShader(program, s);
    }
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error("the shaders do not link: " + gl.getProgramInfoLog(program));
    return program;
  }

  async function start() {
    let meta;
    try {
      meta = JSON.parse($("hs-meta").textContent);
    } catch (e) {
      return fail("its description is not JSON (" + e.message + ")");
    }
    page.meta = meta;
    document.title = meta.title;
    $("heading").textContent = meta.title;
    let bytes;
    try {
      bytes = await inflate(fromBase64($("hs-payload").textContent));
    } catch (e) {
      return fail("its complex is damaged (the data does not unpack: " + e.message + ")");
    }
    if (bytes.length !== meta.bytes || fnv1a(bytes) !== meta.checksum)
      return fail("its complex is damaged (" + bytes.length + " bytes unpacked, checksum " + fnv1a(bytes).toString(16) +
                  "; expected " + meta.bytes + " bytes, checksum " + meta.checksum.toString(16) + ")");
    const gl = $("view").getContext("webgl2", { antialias: true, preserveDrawingBuffer: true });
    if (!gl) return fail("this browser has no WebGL2");
    let M;
    try {
      M = await HsSlicer();
    } catch (e) {
      return fail("its slicer does not start (" + e.message + ")");
    }
    const V = meta.vertices, T = meta.tets;
    const D = meta.double_point_vertices || 0, F = meta.double_point_triangles || 0;
    const parts = [["position", 16 * V], ["normal4", meta.exact_normals ? 16 * V : 0], ["tets", 16 * T], ["glue", 16 * T],
                   ["dp_position", 16 * D], ["dp_triangles", 12 * F]];
    const ptr = {};
    let at = 0;
    for (const [name, n] of parts) {
      ptr[name] = M._malloc(Math.max(n, 16));
      M.HEAPU8.set(bytes.subarray(at, at + n), ptr[name]);
      at += n;
    }
    const position = new Float32Array(bytes.buffer, 0, 4 * V);  // kept: the offsets' range, the framing
    if (M._hs_web_load(V, T, ptr.position, ptr.normal4, ptr.tets, ptr.glue, meta.exact_normals ? 1 : 0,
                       meta.non_orientable ? 1 : 0) !== 0)
      return fail("the slicer refuses its complex: " + M.UTF8ToString(M._hs_web_error()));
    if (F > 0 && M._hs_web_load_double_points(D, F, ptr.dp_position, ptr.dp_triangles) !== 0)
      return fail("the slicer refuses its double points: " + M.UTF8ToString(M._hs_web_error()));
    if (F === 0) M._free(ptr.dp_position), M._free(ptr.dp_triangles);
    run(gl, M, meta, position);
  }

  function run(gl, M, meta, position) {
    const canvas = $("view");
    const state = { offset: 0, ax: 0, ay: 0, az: 0, azimuth: -35, elevation: 30, distance: 0 };
    const folded = M._hs_web_folded() === 1;
    let range = [0, 1], frameBox = null, section = null, dirty = true;
    // The complex's offsets along w: the timeline's ends.
    const wRange = [Infinity, -Infinity];
    for (let v = 0; v < meta.vertices; ++v)
      wRange[0] = Math.min(wRange[0], position[4 * v + 3]), wRange[1] = Math.max(wRange[1], position[4 * v + 3]);

    // The timeline's merged intervals (timeline --json's "timeline"), the unbounded ends at the
    // complex's range along w.
    function merged() {
      const tl = Array.isArray(meta.timeline) ? meta.timeline : [];
      return tl.map((x) => ({ lo: x.lo === null ? wRange[0] : x.lo, hi: x.hi === null ? wRange[1] : x.hi, section: x.section }));
    }

    // The normal turned from w toward x, then y, then z: unit by construction.
    function normal() {
      const r = Math.PI / 180, a = state.ax * r, b = state.ay * r, c = state.az * r;
      return [Math.sin(a), Math.cos(a) * Math.sin(b), Math.cos(a) * Math.cos(b) * Math.sin(c),
              Math.cos(a) * Math.cos(b) * Math.cos(c)];
    }
    // The offsets the complex spans along the normal, and the box its projection onto the
    // hyperplane's basis fills (every parallel section lies in it: the camera frames it once).
    function measure(basis) {
      const n = normal();
      let lo = Infinity, hi = -Infinity;
      const blo = [Infinity, Infinity, Infinity], bhi = [-Infinity, -Infinity, -Infinity];
      for (let v = 0; v < meta.vertices; ++v) {
        const x = position[4 * v], y = position[4 * v + 1], z = position[4 * v + 2], w = position[4 * v + 3];
        const s = n[0] * x + n[1] * y + n[2] * z + n[3] * w;
        lo = Math.min(lo, s); hi = Math.max(hi, s);
        if (basis)
          for (let k = 0; k < 3; ++k) {
            const p = basis[4 * k] * x + basis[4 * k + 1] * y + basis[4 * k + 2] * z + basis[4 * k + 3] * w;
            blo[k] = Math.min(blo[k], p); bhi[k] = Math.max(bhi[k], p);
          }
      }
      range = [lo, hi];
      if (basis) frameBox = [blo, bhi];
    }

    let program, lineProgram;
    try {
      program = makeProgram(gl, VERTEX_SHADER, FRAGMENT_SHADER);
      lineProgram = makeProgram(gl, LINE_VERTEX_SHADER, LINE_FRAGMENT_SHADER);
    } catch (e) {
      return fail(e.message);
    }
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const buffers = { position: gl.createBuffer(), normal: gl.createBuffer(), colour: gl.createBuffer(), index: gl.createBuffer() };
    gl.bindBuffer(gl.ARRAY_BUFFER, buffers.position);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 16, 0);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffers.normal);
    gl.enableVertexAttribArray(1);
    gl.vertexAttribPointer(1, 3, gl.FLOAT, false, 16, 0);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffers.colour);
    gl.enableVertexAttribArray(2);
    gl.vertexAttribPointer(2, 4, gl.UNSIGNED_BYTE, true, 4, 0);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffers.index);
    const uView = gl.getUniformLocation(program, "view"), uProjection = gl.getUniformLocation(program, "projection");
    const lineVao = gl.createVertexArray();
    gl.bindVertexArray(lineVao);
    const lineBuffers = { position: gl.createBuffer(), index: gl.createBuffer() };
    gl.bindBuffer(gl.ARRAY_BUFFER, lineBuffers.position);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 16, 0);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, lineBuffers.index);
    gl.bindVertexArray(null);
    const lView = gl.getUniformLocation(lineProgram, "view"), lProjection = gl.getUniformLocation(lineProgram, "projection");

    // One section by the slicer, its arrays uploaded as they lie in the module's memory.
    function slice() {
      const n = normal();
      const t0 = performance.now();
      const tris = M._hs_web_slice(n[0], n[1], n[2], n[3], state.offset);
      if (tris < 0) return fail("the slicer failed: " + M.UTF8ToString(M._hs_web_error()));
      const nv = M._hs_web_vertices();
      const f32 = (p, n) => new Float32Array(M.HEAPF32.buffer, p, n);
      gl.bindVertexArray(vao);
      gl.bindBuffer(gl.ARRAY_BUFFER, buffers.position);
      gl.bufferData(gl.ARRAY_BUFFER, f32(M._hs_web_positions(), 4 * nv), gl.DYNAMIC_DRAW);
      gl.bindBuffer(gl.ARRAY_BUFFER, buffers.normal);
      gl.bufferData(gl.ARRAY_BUFFER, f32(M._hs_web_normals(), 4 * nv), gl.DYNAMIC_DRAW);
      gl.bindBuffer(gl.ARRAY_BUFFER, buffers.colour);
      gl.bufferData(gl.ARRAY_BUFFER, new Uint8Array(M.HEAPU8.buffer, M._hs_web_rgba(), 4 * nv), gl.DYNAMIC_DRAW);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffers.index);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(M.HEAPU32.buffer, M._hs_web_triangles(), 3 * tris), gl.DYNAMIC_DRAW);
      section = {
        offset: state.offset, normal: n, triangles: tris, vertices: nv, active_tets: M._hs_web_active_tets(),
        euler: M._hs_web_euler(), components: M._hs_web_components(), watertight: M._hs_web_watertight() === 1,
        orientable: M._hs_web_orientable() === 1, named: M.UTF8ToString(M._hs_web_named()),
        slice_ms: performance.now() - t0,
        crossing_curves: M._hs_web_crossing_curves(), crossing_segments: M._hs_web_crossing_segments(),
      };
      gl.bindVertexArray(lineVao);
      gl.bindBuffer(gl.ARRAY_BUFFER, lineBuffers.position);
      gl.bufferData(gl.ARRAY_BUFFER, f32(M._hs_web_crossing_point_data(), 4 * M._hs_web_crossing_points()), gl.DYNAMIC_DRAW);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, lineBuffers.index);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(M.HEAPU32.buffer, M._hs_web_crossing_segment_data(),
                                                             2 * section.crossing_segments), gl.DYNAMIC_DRAW);
      gl.bindVertexArray(null);
      if (!frameBox) measure(Array.from(new Float32Array(M.HEAPF32.buffer, M._hs_web_basis(), 16)));
      showStats();
      dirty = true;
    }

    function showStats() {
      const s = section;
      $("offset-value").textContent = (meta.field ? meta.field + " = " + (s.offset / meta.field_scale).toFixed(4)
                                                  : "w0 = " + s.offset.toFixed(4));
      for (const k of ["ax", "ay", "az"]) $(k + "-value").textContent = state[k].toFixed(1) + "\u00b0";
      $("stats").innerHTML = "";
      const named = document.createElement("div");
      named.id = "named";
      named.textContent = s.triangles ? s.named : "empty: the hyperplane misses the manifold";
      $("stats").append(named, s.triangles + " triangles, " + s.vertices + " vertices, " + s.active_tets +
                        " cut tetrahedra\nEuler characteristic " + s.euler + ", " + s.components + " component" +
                        (s.components === 1 ? "" : "s") + (s.watertight ? ", closed" : "") + "\nnormal (" +
                        s.normal.map((x) => x.toFixed(3)).join(", ") + ")" +
                        (s.crossing_curves ? "\ncrosses itself along " + s.crossing_curves + " curve" +
                                             (s.crossing_curves === 1 ? "" : "s") + " (white)" : "") +
                        (meta.double_points_note ? "\n" + meta.double_points_note : ""));
      drawTimeline();
    }

    // The timeline strip: the merged intervals of the sections along w (timeline --json), named,
    // with a marker at the current offset; another normal has no timeline here.
    function drawTimeline() {
      const c = $("timeline"), g = c.getContext("2d"), W = c.width, H = c.height;
      g.clearRect(0, 0, W, H);
      const m = merged();
      if (!m.length) return;
      const alongW = state.ax === 0 && state.ay === 0 && state.az === 0;
      const lo = m[0].lo, hi = m[m.length - 1].hi;
      const X = (d) => ((d - lo) / (hi - lo || 1)) * W;
      g.globalAlpha = alongW ? 1 : 0.35;
      g.font = "20px system-ui, sans-serif";
      m.forEach((x, i) => {
        g.fillStyle = x.section === "empty" ? "#2a2a30" : i % 2 ? "#3a4a6a" : "#4a5a3a";
        g.fillRect(X(x.lo), 4, Math.max(1, X(x.hi) - X(x.lo) - 1), 34);
        g.save();
        g.beginPath();
        g.rect(X(x.lo), 0, X(x.hi) - X(x.lo) - 4, H);
        g.clip();
        g.fillStyle = "#fff";
        g.fillText(x.section === "empty" ? "" : x.section, X(x.lo) + 4, 28);
        g.restore();
      });
      g.globalAlpha = 1;
      g.fillStyle = "#ccc";
      g.font = "18px system-ui, sans-serif";
      g.fillText(alongW ? "timeline along w" : "timeline along w (the normal is turned: not this sweep's)", 2, H - 4);
      if (alongW) {
        g.fillStyle = "#ffd400";
        g.fillRect(X(state.offset) - 2, 0, 4, 42);
      }
    }

    // The colour bar of the orientation angle, from the slicer's own colour map.
    function drawBar() {
      const c = $("bar"), g = c.getContext("2d"), W = c.width, H = c.height, top = folded ? Math.PI / 2 : Math.PI;
      for (let x = 0; x < W; ++x) {
        const rgba = M._hs_web_colour((x + 0.5) / W * top) >>> 0;
        g.fillStyle = "rgb(" + (rgba & 255) + "," + ((rgba >>> 8) & 255) + "," + ((rgba >>> 16) & 255) + ")";
        g.fillRect(x, 0, 1, H - 24);
      }
      g.fillStyle = "#ccc";
      g.font = "20px system-ui, sans-serif";
      g.fillText("orientation angle 0", 0, H - 2);
      const end = folded ? "\u03c0/2 (folded: non-orientable)" : "\u03c0";
      g.fillText(end, W - g.measureText(end).width, H - 2);
      page.folded = folded;
    }

    // Frames the current section's box, as `hyperslice render` frames the one it draws (the page
    // otherwise frames the complex's projection, which holds every parallel section).
    function frameSection() {
      const nv = M._hs_web_vertices();
      if (!nv) return;
      const p = new Float32Array(M.HEAPF32.buffer, M._hs_web_positions(), 4 * nv);
      const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      for (let v = 0; v < nv; ++v)
        for (let k = 0; k < 3; ++k) lo[k] = Math.min(lo[k], p[4 * v + k]), hi[k] = Math.max(hi[k], p[4 * v + k]);
      frameBox = [lo, hi];
      state.distance = 0;
      dirty = true;
    }

    function camera() {
      const [lo, hi] = frameBox;
      const target = [0, 1, 2].map((k) => 0.5 * (lo[k] + hi[k]));
      const radius = Math.max(0.5 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]), 1e-3);
      const fov = 30 * Math.PI / 180;
      const distance = state.distance > 0 ? state.distance : 1.08 * radius / Math.sin(fov / 2);
      const az = state.azimuth * Math.PI / 180, el = state.elevation * Math.PI / 180;
      const eye = [target[0] + distance * Math.cos(el) * Math.cos(az), target[1] + distance * Math.cos(el) * Math.sin(az),
                   target[2] + distance * Math.sin(el)];
      return { view: lookAt(eye, target, [0, 0, 1]), fov, distance };
    }

    function draw() {
      const dpr = window.devicePixelRatio || 1;
      const w = Math.round(canvas.clientWidth * dpr), h = Math.round(canvas.clientHeight * dpr);
      if (canvas.width !== w || canvas.height !== h) canvas.width = w, canvas.height = h;
      gl.viewport(0, 0, w, h);
      gl.clearColor(0.06, 0.06, 0.08, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.enable(gl.DEPTH_TEST);
      const cam = camera();
      gl.useProgram(program);
      gl.uniformMatrix4fv(uView, false, cam.view);
      gl.uniformMatrix4fv(uProjection, false, perspective(cam.fov, w / h, 0.01 * cam.distance, 10 * cam.distance));
      gl.bindVertexArray(vao);
      if (section.triangles) gl.drawElements(gl.TRIANGLES, 3 * section.triangles, gl.UNSIGNED_INT, 0);
      if (section.crossing_segments) {
        gl.useProgram(lineProgram);
        gl.uniformMatrix4fv(lView, false, cam.view);
        gl.uniformMatrix4fv(lProjection, false, perspective(cam.fov, w / h, 0.01 * cam.distance, 10 * cam.distance));
        gl.bindVertexArray(lineVao);
        gl.drawElements(gl.LINES, 2 * section.crossing_segments, gl.UNSIGNED_INT, 0);
      }
      gl.bindVertexArray(null);
      dirty = false;
    }

    function loop() {
      if (dirty) draw();
      requestAnimationFrame(loop);
    }

    function setOffset(d) {
      state.offset = Math.min(range[1], Math.max(range[0], d));
      $("offset").value = String(Math.round(1000 * (state.offset - range[0]) / (range[1] - range[0] || 1)));
      slice();
    }
    function setNormal(ax, ay, az) {
      const t = (state.offset - range[0]) / (range[1] - range[0] || 1);
      state.ax = ax; state.ay = ay; state.az = az;
      for (const k of ["ax", "ay", "az"]) $(k).value = String(state[k]);
      frameBox = null;
      measure(null);
      state.offset = range[0] + t * (range[1] - range[0]);
      slice();
    }

    // The view as a URL fragment: offset, the normal's three angles, the camera.
    function link() {
      const f = "o=" + state.offset + "&n=" + [state.ax, state.ay, state.az].join(",") + "&cam=" +
                [state.azimuth, state.elevation, state.distance].map((x) => +x.toFixed(4)).join(",");
      return location.href.split("#")[0] + "#" + f;
    }
    function restore(fragment) {
      const p = new URLSearchParams(fragment.replace(/^#/, ""));
      const num = (s) => s.split(",").map(Number).filter((x) => Number.isFinite(x));
      if (p.has("n")) {
        const n = num(p.get("n"));
        if (n.length === 3) state.ax = n[0], state.ay = n[1], state.az = n[2];
      }
      if (p.has("cam")) {
        const c = num(p.get("cam"));
        if (c.length === 3) state.azimuth = c[0], state.elevation = c[1], state.distance = c[2];
      }
      for (const k of ["ax", "ay", "az"]) $(k).value = String(state[k]);
      measure(null);
      let d = 0.5 * (range[0] + range[1]);
      if (p.has("o") && Number.isFinite(Number(p.get("o")))) d = Number(p.get("o"));
      else if (meta.default_offset !== undefined && state.ax === 0 && state.ay === 0 && state.az === 0) d = meta.default_offset;
      setOffset(d);
    }

    function change(direction) {
      if (state.ax || state.ay || state.az) return;
      const m = merged();
      const k = m.findIndex((x) => state.offset > x.lo && state.offset <= x.hi);
      const j = k < 0 ? (direction > 0 ? m.findIndex((x) => x.lo >= state.offset) : m.length - 1) : k + direction;
      if (j >= 0 && j < m.length) setOffset(0.5 * (m[j].lo + m[j].hi));
    }

    $("offset").addEventListener("input", (e) => setOffset(range[0] + (Number(e.target.value) / 1000) * (range[1] - range[0])));
    for (const k of ["ax", "ay", "az"])
      $(k).addEventListener("input", () => setNormal(Number($("ax").value), Number($("ay").value), Number($("az").value)));
    $("frame").addEventListener("click", frameSection);
    $("prev").addEventListener("click", () => change(-1));
    $("next").addEventListener("click", () => change(1));
    $("save").addEventListener("click", () => {
      draw();
      canvas.toBlob((blob) => {
        const a = document.createElement("a");
        a.href = URL.createObjectURL(blob);
        a.download = (meta.name || "section") + "_" + state.offset.toFixed(3) + ".png";
        a.click();
      });
    });
    $("copy").addEventListener("click", () => {
      const box = $("link");
      box.hidden = false;
      box.value = link();
      box.select();
      if (navigator.clipboard) navigator.clipboard.writeText(box.value).catch(() => {});
    });
    window.addEventListener("keydown", (e) => {
      const step = (range[1] - range[0]) / (e.shiftKey ? 20 : 200);
      if (e.key === "ArrowRight") setOffset(state.offset + step);
      else if (e.key === "ArrowLeft") setOffset(state.offset - step);
      else if (e.key === "]") change(1);
      else if (e.key === "[") change(-1);
    });
    let drag = null;
    canvas.addEventListener("pointerdown", (e) => { drag = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener("pointerup", () => { drag = null; });
    canvas.addEventListener("pointermove", (e) => {
      if (!drag) return;
      state.azimuth -= 0.4 * (e.clientX - drag[0]);
      state.elevation = Math.max(-89, Math.min(89, state.elevation + 0.4 * (e.clientY - drag[1])));
      drag = [e.clientX, e.clientY];
      dirty = true;
    });
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      if (!(state.distance > 0)) state.distance = camera().distance;
      state.distance *= Math.exp(0.001 * e.deltaY);
      dirty = true;
    }, { passive: false });
    window.addEventListener("resize", () => { dirty = true; });
    window.addEventListener("hashchange", () => restore(location.hash));

    drawBar();
    restore(location.hash);
    draw();
    page.first_picture_ms = performance.now();
    requestAnimationFrame(loop);

    // For the reader's console and the tests.
    Object.assign(page, {
      section: () => Object.assign({}, section),
      state: () => Object.assign({ range: range.slice() }, state),
      setOffset: (d) => { setOffset(d); draw(); return page.section(); },
      setNormal: (ax, ay, az) => { setNormal(ax, ay, az); draw(); return page.section(); },
      restore: (fragment) => { restore(fragment); draw(); return page.state(); },
      link,
      // The picture alone, the whole window (as `hyperslice render` draws it), or with the panel.
      frameSection: () => { frameSection(); draw(); },
      showPanel: (on) => { $("panel").hidden = !on; document.body.classList.toggle("bare", !on); draw(); },
      nextChange: () => { change(1); return page.section(); },
      // Frames per second while the offset moves across its range, by this page's own clock:
      // each frame one slice and one picture, finished (gl.finish) before the next.
      measureFps: (frames) => new Promise((done) => {
        let k = 0;
        const t0 = performance.now();
        const [lo, hi] = range;
        function step() {
          setOffset(lo + (hi - lo) * (0.05 + 0.9 * (k / frames)));
          draw();
          gl.finish();
          if (++k < frames) requestAnimationFrame(step);
          else done({ frames, seconds: (performance.now() - t0) / 1000, fps: frames / ((performance.now() - t0) / 1000) });
        }
        requestAnimationFrame(step);
      }),
    });
    resolveReady(page.section());
  }

  start().catch((e) => fail(String(e && e.message || e)));
})();
