"""Exact ridges of polynomial parametric surfaces (thesis ch. 6-7).

Everything is exact: coefficients are Python ints, box corners :class:`fractions.Fraction`.

>>> from jetridge import polysurf
>>> s = polysurf.read_surface("examples/bezier44.surf")
>>> curve = polysurf.ridge_curve(s)          # the ridge polynomial P (Thm. 14)
>>> curve.P.terms, curve.P.total_degree
>>> u = polysurf.umbilics(s)                  # exact umbilics in certified boxes (§7.3.2)
>>> u.in_domain, u.boxes[0], u.ridges[0]

Surface text (one statement per line, ``#`` comments; numbers exact, ``0.15`` is 3/20)::

    domain U0 U1 V0 V1            # required except for bezier ([0,1]^2)
    height <poly>                 # Phi(u, v) = (u, v, h(u, v))
    x <poly> / y <poly> / z <poly>  # a general parameterization
    bezier M N                    # then (M+1)(N+1) control points "X Y Z", row by row (v index)

Long computations release the GIL and stop at their next step on Ctrl-C (KeyboardInterrupt),
when ``progress`` raises, or when ``time_limit`` seconds have passed (TimeoutError).
"""

from __future__ import annotations

import os
from fractions import Fraction

import numpy as np

from . import _jetridge

__all__ = [
    "Surface",
    "Polynomial",
    "RidgeCurve",
    "Umbilics",
    "Plot",
    "Topology",
    "read_surface",
    "parse_surface",
    "ridge_curve",
    "turning_curve",
    "umbilics",
    "plot",
    "topology",
    "view",
]

#: Pixel colours of :attr:`Plot.lit` (third column).
PIXEL_COLOURS = ("none", "blue", "red", "both", "undecided", "uncoloured")
#: Vertex kinds of :attr:`Topology.kind`.
VERTEX_KINDS = ("umbilic-1", "umbilic-3", "purple", "critical", "border", "regular")
#: Edge colours of :attr:`Topology.edge_color`.
EDGE_COLOURS = ("none", "blue", "red")


def _fspath(path):
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError("path must be a str or os.PathLike")
    return os.fspath(path)


def _fraction(text):
    return Fraction(text)


def _box(t):
    return tuple(Fraction(x) for x in t)


def _time_limit(time_limit):
    if time_limit is None:
        return 0.0
    if isinstance(time_limit, bool) or not isinstance(time_limit, (int, float)):
        raise TypeError("time_limit must be None or a number of seconds")
    if not time_limit > 0:
        raise ValueError(f"time_limit {time_limit}: must be positive (seconds)")
    return float(time_limit)


def _progress(progress):
    if progress is not None and not callable(progress):
        raise TypeError("progress must be None or a callable progress(step)")
    return progress


def _width(width):
    if isinstance(width, bool) or not isinstance(width, (int, Fraction, str)):
        if isinstance(width, float):
            width = Fraction(width)
        else:
            raise TypeError("width must be an int, a Fraction or a string such as '1/1000000'")
    w = Fraction(width)
    if w <= 0:
        raise ValueError(f"width {w}: must be positive")
    return str(w)


class Polynomial:
    """An integer polynomial in u and v.

    ``text``: one line ``c*u^i*v^j + ...`` (Singular, Maple, PARI/GP read it; what the command
    line writes); ``exponents``: (t, 2) int64 array of (i, j); ``coefficients``: list of t Python
    ints, in lex order u > v, highest first.
    """

    __slots__ = ("text", "exponents", "coefficients")

    def __init__(self, parts):
        self.text, self.exponents, coeffs = parts
        self.coefficients = [int(c) for c in coeffs]

    @property
    def terms(self):
        return len(self.coefficients)

    @property
    def total_degree(self):
        return int(self.exponents.sum(axis=1).max()) if self.terms else -1

    @property
    def degree_u(self):
        return int(self.exponents[:, 0].max()) if self.terms else -1

    @property
    def degree_v(self):
        return int(self.exponents[:, 1].max()) if self.terms else -1

    def __call__(self, u, v):
        """Exact value at rational (u, v) (ints or Fractions)."""
        u, v = Fraction(u), Fraction(v)
        return sum(c * u ** int(i) * v ** int(j) for c, (i, j) in zip(self.coefficients, self.exponents))

    def __str__(self):
        return self.text

    def __repr__(self):
        return f"<Polynomial: {self.terms} terms, total degree {self.total_degree}>"


class Surface:
    """A polynomial parametric surface Phi(u, v) = (x, y, z) on a rational domain.

    ``kind`` ("height", "parametric", "bezier"), ``domain`` (u0, u1, v0, v1) as Fractions,
    ``x``, ``y``, ``z`` as text, ``total_degree``.
    """

    def __init__(self, text, source="<string>", *, max_degree=30):
        if not isinstance(text, str):
            raise TypeError("text must be a str (the surface file's contents)")
        if isinstance(max_degree, bool) or not isinstance(max_degree, int) or not 1 <= max_degree <= 1000:
            raise ValueError("max_degree must be an integer 1..1000")
        self._s = _jetridge._Surface.parse(text, str(source), max_degree)

    kind = property(lambda self: self._s.kind)
    domain = property(lambda self: tuple(Fraction(x) for x in self._s.domain))
    x = property(lambda self: self._s.xyz[0])
    y = property(lambda self: self._s.xyz[1])
    z = property(lambda self: self._s.xyz[2])
    total_degree = property(lambda self: self._s.total_degree)

    def __repr__(self):
        return f"<polysurf.Surface: {self.kind}, total degree {self.total_degree}, domain {self.domain}>"


def parse_surface(text, source="<string>", *, max_degree=30):
    """A :class:`Surface` from its text; errors (ValueError) name ``source``, the line and column."""
    return Surface(text, source, max_degree=max_degree)


def read_surface(path, *, max_degree=30):
    """A :class:`Surface` from a file (``examples/*.surf``)."""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError("path must be a str or os.PathLike")
    path = os.fspath(path)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return Surface(text, path, max_degree=max_degree)


class RidgeCurve:
    """The ridge curve P = 0 of a surface (Thm. 14): ``P`` (:class:`Polynomial`, primitive,
    positive leading coefficient; the command line's ``polysurf curve``), ``a``, ``b``, ``ap``,
    ``bp`` (Lemma 4), ``detI_power`` (times det I was divided out), ``seconds``."""

    def __init__(self, surface, curve):
        self.surface = surface
        self._c = curve
        self.P = Polynomial(curve.P)
        self.detI_power = curve.detI_power
        self.seconds = curve.seconds

    def _abab(self):
        return [Polynomial(p) for p in self._c.abab]

    a = property(lambda self: self._abab()[0])
    b = property(lambda self: self._abab()[1])
    ap = property(lambda self: self._abab()[2])
    bp = property(lambda self: self._abab()[3])

    def __repr__(self):
        return f"<polysurf.RidgeCurve: P {self.P.terms} terms, total degree {self.P.total_degree}>"


def _surface(surface):
    if isinstance(surface, (str, os.PathLike)):
        return read_surface(surface)
    if not isinstance(surface, Surface):
        raise TypeError("surface must be a polysurf.Surface or a path to a surface file")
    return surface


def ridge_curve(surface, *, check="exact", time_limit=None, progress=None):
    """The exact ridge polynomial P of ``surface`` (a :class:`Surface` or a path).

    check: "exact" (identities of Thm. 14 as polynomials), "modular" (at random points modulo a
    prime) or "none". progress(step) is called with each step's name. Returns :class:`RidgeCurve`.
    """
    s = _surface(surface)
    c = _jetridge._ridge_curve(s._s, check, _time_limit(time_limit), _progress(progress))
    return RidgeCurve(s, c)


def turning_curve(curve, *, check="exact", time_limit=None, progress=None):
    """The turning-point polynomial Q (Thm. 15) of a :class:`RidgeCurve` (or a surface, whose
    ridge curve is computed first): turning points are the solutions of P = Q = 0.
    Returns :class:`Polynomial` (the command line's ``polysurf turning``)."""
    if not isinstance(curve, RidgeCurve):
        curve = ridge_curve(curve, check=check, time_limit=time_limit, progress=progress)
    parts, _, _ = curve._c.turning(check, _time_limit(time_limit), _progress(progress))
    return Polynomial(parts)


class Umbilics:
    """The exact umbilics, solutions of S_u = {A - D = B = C = 0} (§7.3.2).

    ``complex_solutions``, ``real_solutions``, ``in_domain`` (counts of distinct solutions);
    ``boxes``: for each in-domain one, by increasing u, (u0, u1, v0, v1) as Fractions, a closed
    box holding exactly it; ``ridges``: 1 or 3 per umbilic (0 if not certified); ``method``,
    ``resultant_degree``, ``eliminant_degree``, ``seconds``. :meth:`json` / :meth:`write_json`:
    the document of ``jetridge polysurf umbilics --json``."""

    def __init__(self, d, u):
        self._u = u
        self.complex_solutions = d["complex_solutions"]
        self.real_solutions = d["real_solutions"]
        self.in_domain = d["in_domain"]
        self.boxes = [_box(b) for b in d["boxes"]]
        self.ridges = np.array(d["ridges"], dtype=np.int32)
        self.method = d["method"]
        self.resultant_degree = d["resultant_degree"]
        self.eliminant_degree = d["eliminant_degree"]
        self.seconds = d["seconds"]

    def json(self):
        """The JSON document of ``jetridge polysurf umbilics --json`` as text."""
        return self._u.json()

    def write_json(self, path):
        _jetridge._write_text(_fspath(path), self.json())

    @property
    def centres(self):
        """(k, 2) float64: the boxes' centres (for plotting)."""
        return np.array([[float((b[0] + b[1]) / 2), float((b[2] + b[3]) / 2)] for b in self.boxes]).reshape(-1, 2)

    def __repr__(self):
        return (f"<polysurf.Umbilics: {self.complex_solutions} complex, {self.real_solutions} real, "
                f"{self.in_domain} in the domain>")


def umbilics(surface, *, width=Fraction(1, 10**6), time_limit=None, progress=None):
    """The exact umbilics of ``surface``, each in a certified box at most ``width`` wide
    (a Fraction, an int or a string such as "1/1000000"). Returns :class:`Umbilics`."""
    s = _surface(surface)
    return Umbilics(*_jetridge._umbilics(s._s, _width(width), _time_limit(time_limit), _progress(progress)))


class Plot:
    """A certified plot of P = 0 on the normalized domain (§7.8).

    ``flags`` (n, n) uint8: ``flags[j, i]`` for pixel (i, j) = [i/n, (i+1)/n] x [j/n, (j+1)/n];
    bit 0 lit (its boundary meets P = 0), bits 1-3 a blue / red / undecided root on it.
    ``lit`` (k, 3) int32 rows (i, j, colour) with colour in :data:`PIXEL_COLOURS`, ordered by j
    then i (the command line's ``--json``). ``counts``: fibres, roots, seconds."""

    def __init__(self, flags, lit, counts):
        self.flags, self.lit, self.counts = flags, lit, counts

    @property
    def resolution(self):
        return self.flags.shape[0]

    def image(self):
        """(n, n, 3) uint8 picture: white background, blue / red / purple (both) / grey
        (undecided) lit pixels, row 0 at v = 1 (top)."""
        rgb = np.array([[255, 255, 255], [0, 0, 255], [255, 0, 0], [160, 0, 160], [128, 128, 128], [0, 0, 0]],
                       dtype=np.uint8)
        n = self.resolution
        img = np.full((n, n, 3), 255, dtype=np.uint8)
        img[self.lit[:, 1], self.lit[:, 0]] = rgb[self.lit[:, 2]]
        return img[::-1]


def plot(curve, *, resolution=256, threads=0, progress=None):
    """The certified plot of a :class:`RidgeCurve` (or a surface) at ``resolution`` n x n pixels
    (1..8192). progress(done, total) counts fibres. Returns :class:`Plot`."""
    if not isinstance(curve, RidgeCurve):
        curve = ridge_curve(curve)
    if isinstance(resolution, bool) or not isinstance(resolution, int) or not 1 <= resolution <= 8192:
        raise ValueError(f"resolution {resolution!r}: must be an integer 1..8192")
    if isinstance(threads, bool) or not isinstance(threads, int) or not 0 <= threads <= 1024:
        raise ValueError(f"threads {threads!r}: must be an integer 0..1024 (0: all cores)")
    return Plot(*curve._c.plot(resolution, threads, _progress(progress)))


class Topology:
    """The certified graph G isotopic to the ridge curve in the domain (§7.7).

    ``kind`` (V,) int32 into :data:`VERTEX_KINDS`; ``boxes``: per vertex (u0, u1, v0, v1)
    Fractions, certified to hold its curve point; ``positions``: per vertex (u, v) Fractions
    (box midpoints); ``edges`` (E, 2) int32 vertex pairs; ``edge_color`` (E,) int32 into
    :data:`EDGE_COLOURS`; ``counts``: vertices by kind name; ``components``;
    ``systems``: for S_u, S_p, S_c, S_b the counts of complex, real and in-domain solutions;
    ``degree_violations``: [] when every vertex has its expected degree; ``fibres``: "v = const",
    or "u = const" when the study points or the graph could not be computed in the fibres
    v = const (``fibres_choice`` says why; "" otherwise). Either way the graph is in the
    surface's own (u, v).

    Files as ``jetridge polysurf topology`` writes them: :meth:`json` / :meth:`write_json`,
    :meth:`svg` / :meth:`write_svg` (G over the domain), :meth:`obj` / :meth:`write_obj`
    (G lifted onto the surface)."""

    def __init__(self, d, t):
        self._t = t
        self.kind = d["kind"]
        self.boxes = [_box(b) for b in d["boxes"]]
        self.positions = [(Fraction(u), Fraction(v)) for u, v in d["positions"]]
        self.edges = d["edges"]
        self.edge_color = d["edge_color"]
        self.counts = dict(d["counts"])
        self.components = d["components"]
        self.systems = {k: dict(v) for k, v in d["systems"].items()}
        self.degree_violations = list(d["degree_violations"])
        self.fibres = d["fibres"]
        self.fibres_choice = d["fibres_choice"]

    def json(self):
        """The JSON document of ``--json`` as text."""
        return self._t.json()

    def svg(self):
        """The picture of ``--svg`` as text."""
        return self._t.svg()

    def obj(self):
        """The lifted graph of ``--obj`` as text."""
        return self._t.obj()

    def write_json(self, path):
        _jetridge._write_text(_fspath(path), self.json())

    def write_svg(self, path):
        _jetridge._write_text(_fspath(path), self.svg())

    def write_obj(self, path):
        _jetridge._write_text(_fspath(path), self.obj())

    def __repr__(self):
        return f"<polysurf.Topology: {len(self.kind)} vertices, {len(self.edge_color)} edges, {self.counts}>"


def topology(surface, *, width=Fraction(1, 10**6), threads=1, time_limit=None, progress=None):
    """The certified topology of the ridge curve of ``surface``: study points (Table 7.1) and
    the graph G (§7.7), as ``jetridge polysurf topology`` computes them. About a minute for the
    (4,4) Bézier patch; ``time_limit`` in seconds (TimeoutError); ``threads`` for the study
    points' modular subresultants (0: all cores). Returns :class:`Topology`."""
    s = _surface(surface)
    if isinstance(threads, bool) or not isinstance(threads, int) or not 0 <= threads <= 1024:
        raise ValueError(f"threads {threads!r}: must be an integer 0..1024 (0: all cores)")
    return Topology(*_jetridge._topology(s._s, _width(width), threads, _time_limit(time_limit), _progress(progress)))


def view(surface, path, *, topology=None, grid=200, up="z", title=None, deflate=True):
    """Write the interactive viewer of ``jetridge view SURFACE.surf [--topology G.json]``: Phi
    on a ``grid`` x ``grid`` grid of the domain, coloured by the jets fitted there (the
    defaults of :func:`jetridge.curvature`), and the certified graph of :func:`topology` (a
    :class:`Topology`, optional) on the surface and, with a switch, over the domain (u, v) as
    thesis Fig. 7.4 draws it. One self-contained HTML file (docs/viewer.md)."""
    import jetridge

    s = _surface(surface)
    path = _fspath(path)
    if not path.lower().endswith((".html", ".htm")):
        raise ValueError(f"{path}: the viewer's page must end in .html")
    if isinstance(grid, bool) or not isinstance(grid, int) or not 2 <= grid <= 4096:
        raise ValueError(f"grid {grid!r}: must be an integer 2..4096")
    if up not in ("x", "y", "z", "-x", "-y", "-z"):
        raise ValueError(f"up {up!r}: expected one of x, y, z, -x, -y, -z")
    if topology is not None and not isinstance(topology, Topology):
        raise TypeError(f"topology must be a jetridge.polysurf.Topology (from topology()), not {type(topology).__name__}")
    V, F, uv = _jetridge._surface_grid(s._s, grid)
    c = jetridge.curvature(V, F)
    _jetridge._view_surface(path, s._s, V, F, uv, c.data, None if topology is None else topology.json(),
                            "surface" if title is None else str(title), up, bool(deflate))
