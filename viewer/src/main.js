// jetridge view: the browser side. Reads the page's arrays (written by src/view/viewer_html.cpp),
// draws the mesh, ridges and markers with three.js, and the controls around them.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { colorInto, rangeLabel } from './colors.js';
import { buildPanel } from './panel.js';
import { arrayTimings, readArray } from './arrays.js';
import { buildGraph } from './graph.js';

// Colours are used as given (sRGB, as in the PNG and PLY outputs), not converted.
THREE.ColorManagement.enabled = false;

// What the page exposes to scripts (and to its browser test).
const api = (window.jetridge = { ready: false, errors: [] });
window.addEventListener('error', (e) => api.errors.push(String(e.message)));

// Arrays the first frame does not need, read just after it.
const DEFERRED = ['log10_condition', 'flags', 'd1'];

async function main() {
  // Milliseconds since navigation start at each stage (for the benchmark).
  const timings = (api.timings = { start: performance.now() });
  const meta = JSON.parse(document.getElementById('jr-meta').textContent);
  // A large mesh comes with a coarse copy (src/view/lod.cpp): drawn first, while its full
  // triangles are read after the first frame, and while the view moves.
  const coarse = meta.coarse && meta.arrays.coarse_indices && meta.arrays.normal ? meta.coarse : null;
  const deferred = coarse ? [...DEFERRED, 'indices'] : DEFERRED;
  const arrays = {};
  for (const n of Object.keys(meta.arrays)) if (!deferred.includes(n)) arrays[n] = await readArray(meta, n);
  timings.decoded = performance.now();
  Object.assign(timings, arrayTimings);
  timings.fromBase64 = typeof Uint8Array.fromBase64 === 'function';
  // The rest, once the first frame is drawn (what needs it waits for it).
  let restLoaded;
  const rest = new Promise((resolve) => (restLoaded = resolve));
  const nv = meta.vertices;
  const size = meta.size || 1;

  // ---------------------------------------------------------------- scene
  // Multisampling only where triangles are not already below a pixel: on a large mesh software
  // WebGL (SwiftShader, no GPU) spends most of the first frame's time rasterizing.
  const renderer = new THREE.WebGLRenderer({ antialias: meta.faces <= 500000 });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.setClearColor(0x1b1d22);
  document.body.style.margin = '0';
  document.body.style.overflow = 'hidden';
  document.body.appendChild(renderer.domElement);
  renderer.domElement.id = 'jr-canvas';
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(30, window.innerWidth / window.innerHeight, size * 1e-3, size * 100);
  camera.up.set(...meta.up);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 1.4));
  const key = new THREE.DirectionalLight(0xffffff, 1.6);
  key.position.set(-0.4, 0.6, 1);
  camera.add(key);
  const fill = new THREE.DirectionalLight(0xffffff, 0.5);
  fill.position.set(0.8, -0.2, 0.5);
  camera.add(fill);
  scene.add(camera);

  // ---------------------------------------------------------------- mesh
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(arrays.positions, 3));
  if (!coarse) geometry.setIndex(new THREE.BufferAttribute(arrays.indices, 1));
  // Shading normals: the fitted ones (unit int16) when the page has them, else from the triangles.
  if (arrays.normal) geometry.setAttribute('normal', new THREE.BufferAttribute(arrays.normal, 3, true));
  else geometry.computeVertexNormals();
  const surfaceNormals = geometry.getAttribute('normal');
  const colors = new Uint8Array(3 * nv);
  const colorAttr = new THREE.BufferAttribute(colors, 3, true);
  geometry.setAttribute('color', colorAttr);
  const material = new THREE.MeshLambertMaterial({
    vertexColors: true,
    side: THREE.DoubleSide,
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
  });
  const mesh = new THREE.Mesh(geometry, material);
  scene.add(mesh);
  // The coarse copy: its own (small) arrays, gathered from the mesh's at its vertices.
  let coarseMesh = null, coarseColors = null;
  const gatherCoarse = (src, w) => {
    const cv = arrays.coarse_vertices, out = new src.constructor(w * cv.length);
    for (let i = 0; i < cv.length; ++i) for (let k = 0; k < w; ++k) out[w * i + k] = src[w * cv[i] + k];
    return out;
  };
  function setCoarseShape(positions, normals, normalized) {
    if (!coarseMesh) return;
    coarseMesh.geometry.setAttribute('position', new THREE.BufferAttribute(gatherCoarse(positions, 3), 3));
    coarseMesh.geometry.setAttribute('normal', new THREE.BufferAttribute(gatherCoarse(normals, 3), 3, normalized));
    coarseMesh.geometry.computeBoundingSphere();
  }
  if (coarse) {
    const g = new THREE.BufferGeometry();
    coarseColors = new Uint8Array(3 * arrays.coarse_vertices.length);
    g.setAttribute('color', new THREE.BufferAttribute(coarseColors, 3, true));
    g.setIndex(new THREE.BufferAttribute(arrays.coarse_indices, 1));
    coarseMesh = new THREE.Mesh(g, material);
    setCoarseShape(arrays.positions, arrays.normal, true);
    scene.add(coarseMesh);
  }
  // Which copy is drawn: the full mesh once its triangles are read, except while the view moves
  // when drawing it is slow (software WebGL).
  const draw = { fullRead: !coarse, moving: false, coarseWhileMoving: !!coarse };
  function showMesh() {
    const full = draw.fullRead && !(draw.moving && draw.coarseWhileMoving);
    mesh.visible = full;
    if (coarseMesh) coarseMesh.visible = !full;
    api.drawn = full ? 'full' : 'coarse';
  }
  showMesh();
  api.draw = draw;  // for tests: which copy is drawn while the view moves

  // Scalars by name, from k1, k2, the condition number and the flags.
  const quantities = meta.quantities || [];
  // Each computed when first shown.
  const formulas = {
    mean: (a, b) => 0.5 * (a + b),
    gauss: (a, b) => a * b,
    'shape-index': (a, b) => (2 / Math.PI) * Math.atan2(a + b, a - b),
    curvedness: (a, b) => Math.sqrt(0.5 * (a * a + b * b)),
    'k1-k2': (a, b) => a - b,
  };
  const cache = {};
  function scalarOf(name) {
    if (name === 'k1' || name === 'k2') return arrays[name];
    if (name === 'condition') return arrays.log10_condition;
    if (name === 'flags') return arrays.flags;
    if (!cache[name]) {
      const k1 = arrays.k1, k2 = arrays.k2, f = formulas[name], v = new Float32Array(nv);
      for (let i = 0; i < nv; ++i) v[i] = f(k1[i], k2[i]);
      cache[name] = v;
    }
    return cache[name];
  }
  const view = { quantity: quantities.length ? 'mean' : 'shaded', range: null, domain: false };
  function colorMesh() {
    const q = quantities.find((x) => x.name === view.quantity);
    if (!q) {
      const s = meta.palette.surface;
      for (let i = 0; i < nv; ++i) colors.set(s, 3 * i);
    } else {
      colorInto(colors, meta.palette, q.map, scalarOf(q.name), view.range);
    }
    colorAttr.needsUpdate = true;
    if (coarseMesh) {
      coarseColors.set(gatherCoarse(colors, 3));
      coarseMesh.geometry.getAttribute('color').needsUpdate = true;
    }
    requestRender();
  }

  // ---------------------------------------------------------------- ridges
  const ridge = { classes: [true, true, true, true], crestOnly: false, strength: 0, sharpness: 0, visible: 0 };
  let lines = null;
  const lineMaterial = new LineMaterial({ linewidth: 2.5, vertexColors: true, worldUnits: false });
  if (arrays.segments && arrays.segments.length) {
    lines = new LineSegments2(new LineSegmentsGeometry(), lineMaterial);
    lines.frustumCulled = false;
    scene.add(lines);
  }
  function updateRidges() {
    if (!lines) return;
    const seg = arrays.segments, cls = arrays.segment_class, line = arrays.segment_line;
    const st = arrays.line_strength, sh = arrays.line_sharpness, crest = arrays.line_crest;
    const n = cls.length;
    let k = 0;
    const pos = new Float32Array(6 * n), col = new Float32Array(6 * n);
    const rgb = meta.palette.ridge_class.map((c) => c.map((x) => x / 255));
    for (let s = 0; s < n; ++s) {
      const l = line[s];
      if (!ridge.classes[cls[s]] || st[l] < ridge.strength || sh[l] < ridge.sharpness || (ridge.crestOnly && !crest[l])) continue;
      for (let j = 0; j < 6; ++j) pos[6 * k + j] = seg[6 * s + j];
      const c = rgb[cls[s]];
      col.set(c, 6 * k);
      col.set(c, 6 * k + 3);
      ++k;
    }
    lines.geometry.dispose();
    const g = new LineSegmentsGeometry();
    if (k > 0) {
      g.setPositions(pos.subarray(0, 6 * k));
      g.setColors(col.subarray(0, 6 * k));
    }
    lines.geometry = g;
    lines.visible = k > 0 && !view.domain;
    ridge.visible = k;
    api.visibleSegments = k;
    requestRender();
  }

  // ---------------------------------------------------------------- markers
  const markerRadius = size * 0.011;
  const umbilics = meta.umbilics || [];
  // As in the PNG: more than 500 turning (purple) points start hidden, and more than 100
  // umbilics start with only those at the ends of ridge lines (a scan has hundreds).
  const count = (name) => (arrays[name] ? arrays[name].length / 3 : 0);
  const markers = {
    lemon: true, monstar: true, star: true, r1: true, r3: true,
    onLines: umbilics.length > 100,
    turning: count('turning') <= 500, purple: count('purple') <= 500,
  };
  const umbilicMeshes = [];
  for (const type of ['lemon', 'monstar', 'star'])
    for (const r of [1, 3]) {
      for (const onLine of [false, true]) {
      const list = umbilics.filter((u) => u.type === type && u.ridges === r && !!u.on_line === onLine);
      if (!list.length) continue;
      const shape = r === 1 ? new THREE.SphereGeometry(markerRadius, 16, 12) : new THREE.OctahedronGeometry(markerRadius * 1.4);
      const im = new THREE.InstancedMesh(shape, new THREE.MeshLambertMaterial({ color: new THREE.Color(...meta.palette.umbilic[type].map((x) => x / 255)) }), list.length);
      const m = new THREE.Matrix4();
      list.forEach((u, i) => im.setMatrixAt(i, m.makeTranslation(u.p[0], u.p[1], u.p[2])));
      im.userData = { type, ridges: r, onLine };
      scene.add(im);
      umbilicMeshes.push(im);
      }
    }
  const disc = (() => {
    const c = document.createElement('canvas');
    c.width = c.height = 64;
    const g = c.getContext('2d');
    g.beginPath();
    g.arc(32, 32, 28, 0, 2 * Math.PI);
    g.fillStyle = '#fff';
    g.fill();
    g.lineWidth = 6;
    g.strokeStyle = '#222';
    g.stroke();
    return new THREE.CanvasTexture(c);
  })();
  const pointSets = {};
  for (const name of ['turning', 'purple']) {
    const p = arrays[name];
    if (!p || !p.length) continue;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(p, 3));
    const pts = new THREE.Points(g, new THREE.PointsMaterial({
      size: 7, sizeAttenuation: false, map: disc, alphaTest: 0.5,
      color: new THREE.Color(...meta.palette[name].map((x) => x / 255)),
    }));
    scene.add(pts);
    pointSets[name] = pts;
  }
  function updateMarkers() {
    for (const im of umbilicMeshes)
      im.visible = !view.domain && markers[im.userData.type] && markers['r' + im.userData.ridges] && (im.userData.onLine || !markers.onLines);
    for (const [name, pts] of Object.entries(pointSets)) pts.visible = !view.domain && markers[name];
    requestRender();
  }

  // ---------------------------------------------------------------- principal directions
  let glyphs = null, directionsOn = false;
  async function showDirections(on) {
    await rest;
    if (on && !glyphs && arrays.d1) {
      const pos = arrays.positions, d1 = arrays.d1, nn = arrays.normal, idx = arrays.indices;
      // Glyph length: 0.4 of the mean edge length (on a sample of triangles), longer when subsampled.
      let edge = 0, count = 0;
      for (let t = 0; t < Math.min(idx.length, 30000); t += 3, ++count) {
        const a = 3 * idx[t], b = 3 * idx[t + 1];
        edge += Math.hypot(pos[a] - pos[b], pos[a + 1] - pos[b + 1], pos[a + 2] - pos[b + 2]);
      }
      const stride = Math.max(1, Math.ceil(nv / 40000));
      const half = (0.4 * (edge / Math.max(count, 1))) * Math.sqrt(stride);
      const out = [], col = [];
      const blue = meta.palette.ridge_class[0].map((x) => x / 255), red = meta.palette.ridge_class[2].map((x) => x / 255);
      for (let i = 0; i < nv; i += stride) {
        const d = [d1[3 * i] / 32767, d1[3 * i + 1] / 32767, d1[3 * i + 2] / 32767];
        const n = [nn[3 * i] / 32767, nn[3 * i + 1] / 32767, nn[3 * i + 2] / 32767];
        if (!(d[0] || d[1] || d[2])) continue;
        const e = [n[1] * d[2] - n[2] * d[1], n[2] * d[0] - n[0] * d[2], n[0] * d[1] - n[1] * d[0]];  // d2 = n x d1
        const p = [pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]];
        for (const [v, c] of [[d, blue], [e, red]]) {
          out.push(p[0] - half * v[0], p[1] - half * v[1], p[2] - half * v[2], p[0] + half * v[0], p[1] + half * v[1], p[2] + half * v[2]);
          col.push(...c, ...c);
        }
      }
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(out, 3));
      g.setAttribute('color', new THREE.Float32BufferAttribute(col, 3));
      glyphs = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true }));
      scene.add(glyphs);
    }
    if (glyphs) glyphs.visible = on && !view.domain;
    directionsOn = on;
    requestRender();
  }

  // ---------------------------------------------------------------- camera
  const controls = new OrbitControls(camera, renderer.domElement);
  {
    const v = meta.view || { azimuth: 30, elevation: 25 };
    const f = meta.frame || { a: [1, 0, 0], b: [0, 1, 0], u: meta.up };
    const az = (v.azimuth * Math.PI) / 180, el = (v.elevation * Math.PI) / 180;
    const eye = [0, 1, 2].map((k) => Math.cos(el) * (Math.cos(az) * f.a[k] + Math.sin(az) * f.b[k]) + Math.sin(el) * f.u[k]);
    const dist = (0.5 * size * 1.15) / Math.sin((camera.fov * Math.PI) / 360);
    camera.position.set(eye[0] * dist, eye[1] * dist, eye[2] * dist);
    controls.target.set(0, 0, 0);
    controls.update();
    controls.saveState();
  }
  controls.addEventListener('change', requestRender);
  controls.addEventListener('start', () => { draw.moving = true; showMesh(); });
  controls.addEventListener('end', () => { draw.moving = false; showMesh(); requestRender(); });

  // ---------------------------------------------------------------- certified graph (parametric surfaces)
  let graph = null;
  const frameOf = meta.frame || { a: [1, 0, 0], b: [0, 1, 0], u: meta.up };
  // The domain view faces the viewer from -b with v up: u runs along U x D.
  const D = frameOf.b.map((x) => -x), U = frameOf.u;
  const R = [U[1] * D[2] - U[2] * D[1], U[2] * D[0] - U[0] * D[2], U[0] * D[1] - U[1] * D[0]];
  if (arrays.graph_kind) {
    graph = buildGraph(meta, arrays, size, R, U);
    graph.material.resolution.set(window.innerWidth, window.innerHeight);
    scene.add(graph.group);
  }
  function setDomainView(on) {
    if (!graph) return;
    view.domain = on;
    geometry.setAttribute('position', new THREE.BufferAttribute(on ? graph.flatMesh : arrays.positions, 3));
    geometry.setAttribute('normal', on ? new THREE.BufferAttribute(graph.flatNormals, 3) : surfaceNormals);
    geometry.computeBoundingSphere();
    if (on) setCoarseShape(graph.flatMesh, graph.flatNormals, false);
    else setCoarseShape(arrays.positions, arrays.normal, true);
    graph.place(on);
    updateRidges();
    updateMarkers();
    if (glyphs) glyphs.visible = directionsOn && !on;
    if (on) {
      const dist = (0.5 * size * 1.15) / Math.sin((camera.fov * Math.PI) / 360);
      camera.position.set(D[0] * dist, D[1] * dist, D[2] * dist);
      controls.target.set(0, 0, 0);
      controls.update();
    } else {
      controls.reset();
    }
    requestRender();
  }
  function showGraph(on) {
    if (graph) graph.group.visible = on;
    requestRender();
  }

  // ---------------------------------------------------------------- picking
  const raycaster = new THREE.Raycaster();
  function pick(clientX, clientY) {
    const r = renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hit = raycaster.intersectObject(mesh, false)[0];
    if (!hit) return -1;
    // The nearest corner of the triangle hit.
    const p = geometry.getAttribute('position').array;
    let best = -1, bd = Infinity;
    for (const v of [hit.face.a, hit.face.b, hit.face.c]) {
      const d = Math.hypot(p[3 * v] - hit.point.x, p[3 * v + 1] - hit.point.y, p[3 * v + 2] - hit.point.z);
      if (d < bd) (bd = d), (best = v);
    }
    return best;
  }
  function vertexInfo(v) {
    const c = meta.centre;
    const p = arrays.positions;
    const fmt = (x) => (Number.isFinite(x) ? Number(x).toPrecision(6) : 'nan');
    const lines = [`vertex ${v}`, `position ${[0, 1, 2].map((k) => fmt(p[3 * v + k] + c[k])).join(' ')}`];
    if (arrays.k1) {
      const k1 = arrays.k1[v], k2 = arrays.k2[v];
      lines.push(`k1 ${fmt(k1)}`, `k2 ${fmt(k2)}`, `mean H ${fmt(0.5 * (k1 + k2))}`, `Gaussian K ${fmt(k1 * k2)}`);
      lines.push(`normal ${[0, 1, 2].map((k) => (arrays.normal[3 * v + k] / 32767).toFixed(4)).join(' ')}`);
      lines.push(`condition ${fmt(Math.pow(10, arrays.log10_condition[v]))}`);
      const f = arrays.flags[v];
      const set = meta.palette.flags.filter((e) => f & e.bit).map((e) => e.name);
      lines.push(`flags ${f}${set.length ? ' (' + set.join(', ') + ')' : ''}`);
    }
    return lines.join('\n');
  }
  let down = null;
  renderer.domElement.addEventListener('pointerdown', (e) => (down = [e.clientX, e.clientY]));
  renderer.domElement.addEventListener('pointerup', async (e) => {
    if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
    await rest;  // the full mesh's triangles
    const v = pick(e.clientX, e.clientY);
    panel.showInfo(v >= 0 ? vertexInfo(v) : 'no vertex here');
    api.picked = v;
  });

  // ---------------------------------------------------------------- rendering
  let pending = false;
  let frames = 0;
  function requestRender() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      renderer.render(scene, camera);
      api.frames = ++frames;
      if (frames === 1) firstFrameDrawn();
    });
  }
  // The model is centred in the part of the window right of the panel.
  function frameCamera() {
    const w = window.innerWidth, h = window.innerHeight;
    const panelEl = document.getElementById('jr-panel');
    const left = panelEl ? panelEl.getBoundingClientRect().right : 0;
    camera.aspect = w / h;
    if (left > 0 && left < 0.6 * w) camera.setViewOffset(w, h, -left / 2, 0, w, h);
    else camera.clearViewOffset();
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', () => {
    frameCamera();
    renderer.setSize(window.innerWidth, window.innerHeight);
    lineMaterial.resolution.set(window.innerWidth, window.innerHeight);
    if (graph) graph.material.resolution.set(window.innerWidth, window.innerHeight);
    requestRender();
  });
  lineMaterial.resolution.set(window.innerWidth, window.innerHeight);

  function screenshot() {
    renderer.render(scene, camera);
    renderer.domElement.toBlob((blob) => {
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = (meta.title || 'jetridge').replace(/[^\w.-]+/g, '_') + '.png';
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 1000);
    });
  }

  const panel = buildPanel({
    meta, quantities, view, ridge, markers, umbilics, arrays,
    async setQuantity(name) { if (name === 'condition' || name === 'flags') await rest; view.quantity = name; view.range = null; const q = quantities.find((x) => x.name === name); if (q) view.range = q.range.slice(); colorMesh(); panel.updateBar(); },
    setRange(lo, hi) { view.range = [lo, hi]; colorMesh(); panel.updateBar(); },
    updateRidges, updateMarkers, showDirections, setDomainView, showGraph, graph,
    reset() { controls.reset(); requestRender(); },
    screenshot,
    rangeLabel,
  });
  frameCamera();
  const q0 = quantities.find((x) => x.name === view.quantity);
  if (q0) view.range = q0.range.slice();
  colorMesh();
  panel.updateBar();
  updateRidges();
  updateMarkers();

  // For scripts and tests: where a vertex is on the screen, and picking there.
  api.vertexToScreen = (v) => {
    const q = geometry.getAttribute('position').array;
    return toScreen([q[3 * v], q[3 * v + 1], q[3 * v + 2]]);
  };
  function toScreen(x) {
    const p = new THREE.Vector3(...x).project(camera);
    const r = renderer.domElement.getBoundingClientRect();
    return { x: r.left + ((p.x + 1) / 2) * r.width, y: r.top + ((1 - p.y) / 2) * r.height };
  }
  if (graph) {
    api.graph = { vertices: graph.vertices, edges: graph.edges, counts: graph.counts };
    api.graphVertexToScreen = (i) => toScreen(graph.position(i, view.domain));
  }
  api.pick = pick;
  api.vertexInfo = vertexInfo;

  timings.built = performance.now();
  // The first frame is the one render the set-up above asked for; it is on the screen at the next
  // animation frame; then the deferred arrays.
  function firstFrameDrawn() {
    renderer.getContext().finish();
    timings.rendered = performance.now();
    requestAnimationFrame(async () => {
      api.firstFrameMs = performance.now();
      api.firstDrawn = api.drawn;
      if (coarse) {
        arrays.indices = await readArray(meta, 'indices');
        // The full mesh, timed like the first frame; when it draws fast (a GPU), it is drawn
        // while the view moves too.
        geometry.setIndex(new THREE.BufferAttribute(arrays.indices, 1));
        draw.fullRead = true;
        showMesh();
        const t = performance.now();
        await new Promise((r) => requestAnimationFrame(() => { renderer.render(scene, camera); r(); }));
        await new Promise((r) => requestAnimationFrame(r));
        api.fullFrameMs = performance.now();
        draw.coarseWhileMoving = api.fullFrameMs - t > 100;
        showMesh();
      } else {
        api.fullFrameMs = api.firstFrameMs;
      }
      for (const n of DEFERRED) arrays[n] = await readArray(meta, n);
      timings.deferred = performance.now();
      restLoaded();
      api.ready = true;
    });
  }
  requestRender();
}

main().catch((e) => {
  api.errors.push(String(e && e.stack ? e.stack : e));
  console.error(e);
  const d = document.createElement('pre');
  d.textContent = 'jetridge view: ' + e;
  d.style.color = '#f88';
  document.body.appendChild(d);
});
