// The certified graph G of a parametric surface's ridge curve (polysurf topology): edges in their
// Sign_ridge colours and the vertices that are not regular (umbilics, purple and critical points),
// lifted onto the surface or over the domain (u, v) as in thesis Fig. 7.4, where the mesh is
// flattened to its (u, v) too.
import * as THREE from 'three';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';

const MARKED = { 2: 'critical', 3: 'purple', 4: 'umbilic-1', 5: 'umbilic-3' };

// `R`, `U`: the world directions of u and v in the domain view (right and up on the screen).
export function buildGraph(meta, arrays, size, R, U) {
  const g = meta.graph, pal = meta.palette.graph;
  const kind = arrays.graph_kind, edges = arrays.graph_edges, color = arrays.graph_edge_color;
  const nv = kind.length, ne = color.length, S = g.samples;
  const [u0, u1, v0, v1] = g.domain;
  // The domain drawn with the model's diagonal, centred at the origin, u to the right, v up.
  const scale = size / Math.hypot(u1 - u0, v1 - v0);
  const uc = 0.5 * (u0 + u1), vc = 0.5 * (v0 + v1);
  const flat = (u, v, out, o) => {
    const x = (u - uc) * scale, y = (v - vc) * scale;
    for (let k = 0; k < 3; ++k) out[o + k] = x * R[k] + y * U[k];
  };

  const rgb = (c) => c.map((x) => x / 255);
  const edgeRgb = pal.edge.map(rgb);
  // Lifted: S - 1 segments per edge along Phi; flat: one straight segment per edge.
  const lifted = new Float32Array(6 * (S - 1) * ne), liftedCol = new Float32Array(6 * (S - 1) * ne);
  const straight = new Float32Array(6 * ne), straightCol = new Float32Array(6 * ne);
  const p = arrays.graph_edge_xyz, uv = arrays.graph_uv;
  for (let e = 0, o = 0; e < ne; ++e) {
    const c = edgeRgb[color[e]] || edgeRgb[0];
    for (let s = 0; s + 1 < S; ++s, o += 6) {
      const a = 3 * (e * S + s);
      for (let k = 0; k < 3; ++k) { lifted[o + k] = p[a + k]; lifted[o + 3 + k] = p[a + 3 + k]; }
      liftedCol.set(c, o);
      liftedCol.set(c, o + 3);
    }
    flat(uv[2 * edges[2 * e]], uv[2 * edges[2 * e] + 1], straight, 6 * e);
    flat(uv[2 * edges[2 * e + 1]], uv[2 * edges[2 * e + 1] + 1], straight, 6 * e + 3);
    straightCol.set(c, 6 * e);
    straightCol.set(c, 6 * e + 3);
  }
  const material = new LineMaterial({ linewidth: 2.5, vertexColors: true, worldUnits: false });
  const geometry = (pos, col) => { const x = new LineSegmentsGeometry(); x.setPositions(pos); x.setColors(col); return x; };
  const liftedGeometry = geometry(lifted, liftedCol), flatGeometry = geometry(straight, straightCol);
  const lines = new LineSegments2(liftedGeometry, material);
  lines.frustumCulled = false;

  // Marked vertices: one instanced set per kind, lifted and flat positions.
  const group = new THREE.Group();
  group.add(lines);
  const sets = [];
  const radius = size * 0.009;
  const counts = {};
  for (const [code, name] of Object.entries(MARKED)) {
    const list = [];
    for (let i = 0; i < nv; ++i) if (kind[i] === Number(code)) list.push(i);
    counts[name] = list.length;
    if (!list.length) continue;
    const shape = name === 'umbilic-3' ? new THREE.OctahedronGeometry(radius * 1.5)
      : new THREE.SphereGeometry(name === 'critical' ? radius * 0.6 : radius, 14, 10);
    const im = new THREE.InstancedMesh(shape, new THREE.MeshLambertMaterial({ color: new THREE.Color(...rgb(pal[name])) }), list.length);
    im.frustumCulled = false;
    group.add(im);
    sets.push({ im, list });
  }
  const xyz = arrays.graph_xyz, flatXyz = new Float32Array(3 * nv);
  for (let i = 0; i < nv; ++i) flat(uv[2 * i], uv[2 * i + 1], flatXyz, 3 * i);
  const m = new THREE.Matrix4();
  function place(domain) {
    const q = domain ? flatXyz : xyz;
    for (const { im, list } of sets) {
      list.forEach((v, i) => im.setMatrixAt(i, m.makeTranslation(q[3 * v], q[3 * v + 1], q[3 * v + 2])));
      im.instanceMatrix.needsUpdate = true;
    }
    lines.geometry = domain ? flatGeometry : liftedGeometry;
  }
  place(false);

  // The mesh flattened to (u, v), for the domain view.
  const meshUv = arrays.mesh_uv;
  const flatMesh = new Float32Array((3 * meshUv.length) / 2);
  for (let i = 0; i < meshUv.length / 2; ++i) flat(meshUv[2 * i], meshUv[2 * i + 1], flatMesh, 3 * i);
  // Facing the viewer: R x U.
  const D = [R[1] * U[2] - R[2] * U[1], R[2] * U[0] - R[0] * U[2], R[0] * U[1] - R[1] * U[0]];
  const up = new Float32Array(flatMesh.length);
  for (let i = 0; i < up.length; i += 3) up.set(D, i);

  return {
    group, material, counts, vertices: nv, edges: ne, flatMesh, flatNormals: up, place,
    // Where graph vertex i is drawn in the current view (world coordinates).
    position(i, domain) { const q = domain ? flatXyz : xyz; return [q[3 * i], q[3 * i + 1], q[3 * i + 2]]; },
  };
}
