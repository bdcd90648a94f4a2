// Colour maps of the page, from the palette written by jetridge (palette.hpp): the same tables
// and the same rules as the PNG and PLY outputs.

function interpolate(table, t) {
  if (!(t >= 0)) t = 0;
  if (t > 1) t = 1;
  const x = t * (table.length - 1);
  const i = Math.min(Math.floor(x), table.length - 2);
  const f = x - i;
  const a = table[i], b = table[i + 1];
  return [Math.round(a[0] + f * (b[0] - a[0])), Math.round(a[1] + f * (b[1] - a[1])), Math.round(a[2] + f * (b[2] - a[2]))];
}

// The colour (0..255 x 3) of a value on a map: diverging, sequential, or categorical (flags).
export function colorOf(palette, map, value, range) {
  if (Number.isNaN(value)) return palette.missing;
  if (map === 'categorical') {
    for (const e of palette.flags) if (value & e.bit) return e.rgb;
    return palette.no_flag;
  }
  const t = (value - range[0]) / (range[1] - range[0]);
  return interpolate(map === 'diverging' ? palette.diverging : palette.sequential, t);
}

export function rangeLabel(x) {
  return Number(x).toPrecision(3).replace(/\.?0+e/, 'e').replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '');
}

// All the colours of an array of values at once (3 bytes each into `out`), without allocating.
export function colorInto(out, palette, map, values, range) {
  const n = values.length;
  if (map === 'categorical') {
    for (let i = 0; i < n; ++i) out.set(colorOf(palette, map, values[i], range), 3 * i);
    return;
  }
  const table = map === 'diverging' ? palette.diverging : palette.sequential;
  const m = table.length - 1, flat = new Float32Array(3 * table.length);
  table.forEach((c, i) => flat.set(c, 3 * i));
  const miss = palette.missing, lo = range[0], scale = 1 / (range[1] - range[0]);
  for (let i = 0; i < n; ++i) {
    const v = values[i];
    if (v !== v) {
      out[3 * i] = miss[0]; out[3 * i + 1] = miss[1]; out[3 * i + 2] = miss[2];
      continue;
    }
    let t = (v - lo) * scale;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    const x = t * m, j = Math.min(x | 0, m - 1), f = x - j, a = 3 * j;
    out[3 * i] = Math.round(flat[a] + f * (flat[a + 3] - flat[a]));
    out[3 * i + 1] = Math.round(flat[a + 1] + f * (flat[a + 4] - flat[a + 1]));
    out[3 * i + 2] = Math.round(flat[a + 2] + f * (flat[a + 5] - flat[a + 2]));
  }
}
