// The page's binary arrays (written by src/view/viewer_html.cpp): base64 text in their own
// script elements, deflated after two filters that this file undoes — the byte shuffle (byte 0
// of every element, then byte 1, ...) and the delta (each element the zigzag of its difference
// with the element `delta` places before, in the element's unsigned integers). Inflated by fflate
// in one synchronous call into an array of the known size: the browser's DecompressionStream
// hops through a task per chunk, which once the page has drawn (and the machine is loaded) was
// ten times slower.
import { unzlibSync } from 'fflate';

const TYPES = { f32: Float32Array, u32: Uint32Array, i16: Int16Array, u8: Uint8Array };
const UNSIGNED = { 1: Uint8Array, 2: Uint16Array, 4: Uint32Array };

// Base64 to bytes: the browser's own decoder where there is one, else a table lookup per character.
const B64 = new Uint8Array(128);
'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/'.split('').forEach((c, i) => (B64[c.charCodeAt(0)] = i));
export function decodeBase64(text) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text);
  let n = text.length;
  while (n > 0 && text.charCodeAt(n - 1) === 61) --n;  // '='
  const out = new Uint8Array((n * 3) >> 2);
  let o = 0, i = 0;
  for (; i + 4 <= n; i += 4) {
    const v = (B64[text.charCodeAt(i)] << 18) | (B64[text.charCodeAt(i + 1)] << 12) | (B64[text.charCodeAt(i + 2)] << 6) | B64[text.charCodeAt(i + 3)];
    out[o++] = v >> 16; out[o++] = (v >> 8) & 255; out[o++] = v & 255;
  }
  if (n - i >= 2) {
    const v = (B64[text.charCodeAt(i)] << 18) | (B64[text.charCodeAt(i + 1)] << 12) | (n - i > 2 ? B64[text.charCodeAt(i + 2)] << 6 : 0);
    out[o++] = v >> 16;
    if (n - i > 2) out[o++] = (v >> 8) & 255;
  }
  return out;
}

function unshuffle(bytes, n, w) {
  const out = new Uint8Array(n * w);
  for (let k = 0; k < w; ++k) {
    const plane = bytes.subarray(k * n, (k + 1) * n);
    for (let i = 0, o = k; i < n; ++i, o += w) out[o] = plane[i];
  }
  return out;
}

function undelta(u, stride) {
  // zigzag back: z -> (z >>> 1) ^ -(z & 1); the typed array wraps the sum to its width.
  const n = u.length;
  for (let i = 0; i < Math.min(stride, n); ++i) { const z = u[i]; u[i] = (z >>> 1) ^ -(z & 1); }
  for (let i = stride; i < n; ++i) { const z = u[i]; u[i] = u[i - stride] + ((z >>> 1) ^ -(z & 1)); }
}

const timing = { base64: 0, inflate: 0, filters: 0 };
export const arrayTimings = timing;

// One array of the page, by name (null when the page has none).
export function readArray(meta, name) {
  const a = meta.arrays[name];
  if (!a) return null;
  const Type = TYPES[a.type];
  const w = Type.BYTES_PER_ELEMENT;
  let t = performance.now();
  const raw = decodeBase64(document.getElementById(a.id).textContent);
  timing.base64 += performance.now() - t;
  if (!a.deflate) return new Type(raw.buffer, 0, a.count);
  t = performance.now();
  let bytes = unzlibSync(raw, { out: new Uint8Array(a.count * w) });
  const t1 = performance.now();
  timing.inflate += t1 - t;
  if (a.shuffle && w > 1) bytes = unshuffle(bytes, a.count, w);
  if (a.delta > 0) undelta(new UNSIGNED[w](bytes.buffer, 0, a.count), a.delta);
  timing.filters += performance.now() - t1;
  return new Type(bytes.buffer, 0, a.count);
}
