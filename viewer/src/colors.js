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
