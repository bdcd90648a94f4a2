"""jetridge: differential geometry of surfaces after M. Pouget's thesis (2005).

NumPy in, NumPy out; per-vertex results are aligned with the input vertices.

- :func:`read_mesh`, :func:`read_points`, :func:`write_off`, :func:`write_curvature`:
  files (OFF, OBJ, PLY, STL; XYZ point clouds), as the ``jetridge`` command reads and writes them.
- :func:`curvature`: normals, principal curvatures and directions and the Monge coefficients
  (thesis ch. 4) at every vertex of a mesh, or every point of a cloud (``F=None``).
- :func:`ridges`: umbilics and ridge lines of a triangle mesh (thesis ch. 5).
- :func:`view`: the interactive viewer of ``jetridge view``, one self-contained HTML file.
- :mod:`jetridge.polysurf`: exact ridges, umbilics, certified plot and topology of polynomial
  surfaces (thesis ch. 6-7).

Conventions (as the command line's, see docs/conventions.md): k1 >= k2; the normal points
outward on a closed oriented mesh, so a sphere of radius R has k1 = k2 = -1/R; blue ridges are
those of k1 (zeros of b0), red ones those of k2 (zeros of b3). Lengths are in the units of V,
curvatures in their inverse.

Errors: bad arrays and options raise TypeError (wrong type or dtype) or ValueError (shape,
NaN, empty, out-of-range index, value out of range), with the command line's wording; a file
that cannot be read raises FileNotFoundError or ValueError naming the file. Long computations
release the GIL; Ctrl-C raises KeyboardInterrupt at the library's next progress check.
"""

from __future__ import annotations

import math
import numbers
import os

import numpy as np

from . import _jetridge
from ._jetridge import __version__

__all__ = [
    "__version__",
    "read_mesh",
    "read_points",
    "write_off",
    "write_curvature",
    "curvature",
    "Curvature",
    "ridges",
    "Ridges",
    "view",
    "FLAGS",
    "polysurf",
]

#: Bits of :attr:`Curvature.flags` (docs/conventions.md).
FLAGS = {
    "degree_lowered": 1,
    "points_added": 2,
    "ill_conditioned": 4,
    "failed": 8,
    "isolated": 16,
    "unoriented": 32,
    "boundary": 128,
}

MAX_DEGREE = 9


# ---------------------------------------------------------------- argument checks
def _integer(value, name, lo, hi, hint=""):
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    value = int(value)
    if value < lo or value > hi:
        raise ValueError(f"{name} {value}: must be {lo}..{hi}{hint}")
    return value


def _number(value, name, lo=None, hi=None):
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} {value}: must be finite")
    if lo is not None and value < lo:
        raise ValueError(f"{name} {value:g}: must be at least {lo:g}")
    if hi is not None and value > hi:
        raise ValueError(f"{name} {value:g}: must be at most {hi:g}")
    return value


def _choice(value, name, choices):
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a string, one of {', '.join(choices)}")
    if value not in choices:
        raise ValueError(f"{name} {value!r}: expected one of {', '.join(repr(c) for c in choices)}")
    return value


def _path(path, name="path"):
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"{name} must be a str or os.PathLike, got {type(path).__name__}")
    return os.fspath(path)


def _callable(progress):
    if progress is not None and not callable(progress):
        raise TypeError("progress must be None or a callable progress(done, total)")
    return progress


def _fit_args(degree, monge_degree, fit, frame, rings, neighbors, threads, max_condition, radius=None):
    degree = _integer(degree, "degree", 1, MAX_DEGREE, " (the degree n of the fitted jet)")
    if monge_degree is None:
        monge_degree = min(degree, 4)
    else:
        monge_degree = _integer(monge_degree, "monge_degree", 1, 4)
        if monge_degree > degree:
            raise ValueError(
                f"monge_degree {monge_degree} exceeds degree {degree}: "
                "a degree-n jet gives Monge coefficients up to order n")
    _choice(fit, "fit", ("approx", "interp"))
    _choice(frame, "frame", ("pca", "axis"))
    if rings is not None and neighbors is not None:
        raise ValueError("rings and neighbors exclude each other")
    rings = 0 if rings is None else _integer(rings, "rings", 1, 64)
    neighbors = 0 if neighbors is None else _integer(neighbors, "neighbors", 3, 100000)
    if fit == "interp":
        # Interpolation fits exactly N_n points: another rule would be cut to its first N_n points in
        # ring order, neither the rule asked for nor the nearest points (the CLI's --fit interp).
        n_n = (degree + 1) * (degree + 2) // 2
        for name, value in (("rings", rings), ("neighbors", neighbors if neighbors != n_n else 0)):
            if value:
                raise ValueError(
                    f"fit='interp' uses exactly N_n = {n_n} points (degree {degree}), not {name}={value}: "
                    f"use fit='approx', {name}={value}, or fit='interp' alone")
    threads = _integer(threads, "threads", 0, 1024, " (0: all cores)")
    max_condition = _number(max_condition, "max_condition", lo=1)
    # radius: None is "auto" unless rings, neighbors or interpolation ask for a rule of their own.
    if radius is None:
        radius = "off" if (rings or neighbors or fit == "interp") else "auto"
    elif isinstance(radius, (int, float)) and not isinstance(radius, bool):
        radius = repr(float(radius))
    elif not isinstance(radius, str):
        raise TypeError(f"radius must be a number, 'Rx', 'auto' or 'off', not {type(radius).__name__}")
    if radius != "off" and (rings or neighbors):
        raise ValueError("radius excludes rings and neighbors")
    if radius not in ("off", "auto") and fit == "interp":
        raise ValueError("radius needs fit='approx': interpolation uses exactly N_n points")
    return (degree, monge_degree, fit == "interp", frame == "axis", rings, neighbors, radius, threads, max_condition)


# ---------------------------------------------------------------- files
def read_mesh(path, *, lenient=False):
    """Read a triangle mesh.

    Parameters
    ----------
    path : str or os.PathLike
        OFF, OBJ, PLY (ASCII or binary) or STL, by extension; polygons are fan-triangulated.
        OFF is read in double precision, OBJ, PLY and STL in single precision.
    lenient : bool, default False
        Accept isolated vertices and non-manifold edges instead of refusing the file.

    Returns
    -------
    V : ndarray, float64, shape (n, 3)
    F : ndarray, int32, shape (m, 3)
        Vertex indices, counter-clockwise seen from outside.

    Raises FileNotFoundError for a missing file and ValueError (naming the file) for a
    malformed one or a file without faces.
    """
    path = _path(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such file")
    return _jetridge._read_mesh(path, bool(lenient))


def read_points(path):
    """Read a point cloud: XYZ (``x y z`` or ``x y z nx ny nz`` per line), or any file
    :func:`read_mesh` reads (its vertices, its faces ignored).

    Returns
    -------
    P : ndarray, float64, shape (n, 3)
    N : ndarray, float64, shape (n, 3), or None
        The normals, when every point has one.
    """
    path = _path(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such file")
    return _jetridge._read_points(path)


def write_off(path, V, F):
    """Write a triangle mesh as OFF (exact round-trip decimals), atomically.

    V: (n, 3) float64 or float32; F: (m, 3) int32 or int64.
    """
    _jetridge._write_off(_path(path), V, F)


def write_curvature(path, V, result, F=None):
    """Write a :class:`Curvature` result as the command line does (``jetridge curvature -o``).

    path ending in ``.csv``: one row per vertex with the columns
    ``x,y,z,nx,ny,nz,k1,k2,d1x,d1y,d1z,d2x,d2y,d2z,b0,b1,b2,b3,c0,c1,c2,c3,c4,P1,P2,cond,flags``;
    ``.ply``: binary PLY with the same per-vertex properties plus ``sigma_min`` and ``degree``,
    and the faces F when given. V (n, 3) are the positions written in x, y, z.
    """
    if not isinstance(result, Curvature):
        raise TypeError("result must be a jetridge.Curvature (from jetridge.curvature)")
    _jetridge._write_curvature(_path(path), V, result.data, F)


# ---------------------------------------------------------------- curvature
class Curvature:
    """Per-vertex results of :func:`curvature`; row i is vertex i of the input.

    Every field is a view into :attr:`data`, one structured NumPy array over the library's
    own results (no copy):

    ==============  ===============  ======================================================
    field           shape, dtype     meaning
    ==============  ===============  ======================================================
    normal          (n, 3) float64   unit normal (outward on a closed oriented mesh)
    k1, k2          (n,) float64     principal curvatures, k1 >= k2 (1 / length)
    d1, d2          (n, 3) float64   principal directions; (d1, d2, normal) is direct
    b               (n, 4) float64   third-order Monge coefficients b0..b3 (NaN below degree 3)
    c               (n, 5) float64   fourth-order Monge coefficients c0..c4 (NaN below degree 4)
    P1, P2          (n,) float64     eq. 3.6-3.7 (NaN below degree 4)
    cond            (n,) float64     condition number of the fit's Vandermonde matrix
    sigma_min       (n,) float64     its least singular value
    degree          (n,) int32       degree of the fit actually used
    flags           (n,) uint32      bits of :data:`FLAGS`
    origin          (n, 3) float64   the point of the fitted jet above the vertex
    ==============  ===============  ======================================================

    Derived (computed on access): :attr:`mean_curvature`, :attr:`gaussian_curvature`,
    :attr:`shape_index`, :attr:`curvedness`.
    """

    __slots__ = ("data", "seconds")

    def __init__(self, data, seconds=0.0):
        self.data = data
        #: Wall time of the library's work (adjacency or neighbour search, jets), in seconds.
        self.seconds = seconds

    def __len__(self):
        return len(self.data)

    def __repr__(self):
        failed = int(np.count_nonzero(self.flags & FLAGS["failed"]))
        return f"<jetridge.Curvature: {len(self)} vertices, {failed} failed>"

    normal = property(lambda self: self.data["normal"])
    k1 = property(lambda self: self.data["k1"])
    k2 = property(lambda self: self.data["k2"])
    d1 = property(lambda self: self.data["d1"])
    d2 = property(lambda self: self.data["d2"])
    b = property(lambda self: self.data["b"])
    c = property(lambda self: self.data["c"])
    P1 = property(lambda self: self.data["P1"])
    P2 = property(lambda self: self.data["P2"])
    cond = property(lambda self: self.data["cond"])
    sigma_min = property(lambda self: self.data["sigma_min"])
    degree = property(lambda self: self.data["degree"])
    flags = property(lambda self: self.data["flags"])
    origin = property(lambda self: self.data["origin"])

    @property
    def mean_curvature(self):
        """(k1 + k2) / 2, shape (n,). Negative on a convex surface with outward normals."""
        return 0.5 * (self.k1 + self.k2)

    @property
    def gaussian_curvature(self):
        """k1 k2, shape (n,)."""
        return self.k1 * self.k2

    @property
    def shape_index(self):
        """Koenderink's shape index (2/pi) atan((k1 + k2) / (k1 - k2)) in [-1, 1], shape (n,).

        With outward normals: -1 at a convex cap (both curvatures negative), +1 at a cup,
        0 at a symmetric saddle; at umbilics (k1 = k2) it is +-1 by the sign of k1 + k2
        (0 on a plane)."""
        return (2 / np.pi) * np.arctan2(self.k1 + self.k2, self.k1 - self.k2)

    @property
    def curvedness(self):
        """Koenderink's curvedness sqrt((k1^2 + k2^2) / 2) (1 / length), shape (n,)."""
        return np.sqrt(0.5 * (self.k1 * self.k1 + self.k2 * self.k2))


def curvature(V, F=None, *, degree=4, monge_degree=None, fit="approx", frame="pca", rings=None,
              neighbors=None, radius=None, threads=0, max_condition=1e8, normals=None, lenient=False,
              progress=None):
    """Local differential quantities at every vertex by fitting osculating jets (thesis ch. 4).

    Parameters
    ----------
    V : array_like, float64 or float32, shape (n, 3)
        Vertex positions, C- or Fortran-ordered (float32 is converted exactly).
    F : array_like, int32 or int64, shape (m, 3), or None
        Triangles (vertex indices). None: V is a point cloud and each point's neighbourhood
        is its k nearest neighbours.
    degree : int, default 4
        Degree n of the fitted jet, 1..9 (thesis §4.2).
    monge_degree : int, optional
        Order of the Monge coefficients, 1..4, at most degree; default min(degree, 4)
        (2: normal and curvatures; 3: b; 4: c, P1, P2).
    fit : {"approx", "interp"}, default "approx"
        Least squares on more than N_n = (n+1)(n+2)/2 points, or interpolation on exactly N_n.
    frame : {"pca", "axis"}, default "pca"
        Fitting frame: z = PCA normal of the neighbourhood, or the world axis nearest to it.
    rings : int, optional
        Mesh only: exactly this many whole rings of neighbours (1..64). Default: whole rings
        until more than N_n points (approx) or exactly N_n points (interp); fit="approx" only.
    neighbors : int, optional
        Exactly K points (3..100000): whole rings then the nearest of the next ring (mesh),
        the K nearest neighbours (cloud; default 2 N_n approx, N_n interp); with fit="interp",
        N_n only.
    radius : float, str or None, default None
        Mesh only: a metric neighbourhood, the points within this distance (model units), or
        "Rx" (R mean edge lengths), "auto" (the noise is measured and, when there is any, the
        largest radius still at noise level is used; docs/noise.md) or "off" (the default
        rings). None: "auto", unless rings, neighbors or fit="interp" are given.
    threads : int, default 0
        Threads; 0: all cores. Results do not depend on it.
    max_condition : float, default 1e8
        A fit whose condition number exceeds it is degenerate: the degree is lowered and the
        vertex flagged.
    normals : array_like, shape (n, 3), optional
        Cloud only: normals that orient the result (otherwise a consistent orientation is
        propagated over the neighbour graph).
    lenient : bool, default False
        Mesh only: accept isolated vertices (flagged, NaN) and non-manifold edges.
    progress : callable, optional
        progress(done, total), called now and then with vertex counts.

    Returns
    -------
    Curvature
        Per-vertex arrays aligned with V (see :class:`Curvature`). The same numbers as
        ``jetridge curvature`` on the same input, bit for bit.
    """
    fit_args = _fit_args(degree, monge_degree, fit, frame, rings, neighbors, threads, max_condition, radius)
    data, seconds = _jetridge._curvature(V, F, normals, *fit_args, bool(lenient), _callable(progress))
    return Curvature(data, seconds)


# ---------------------------------------------------------------- ridges
#: Umbilic kinds (:attr:`Ridges.umbilic_kind`), ridge colours and types.
UMBILIC_KINDS = ("lemon", "monstar", "star")
COLORS = ("blue", "red")
TYPES = ("elliptic", "hyperbolic", "mixed")
#: Colour classes of segments (:attr:`Ridges.segment_class`) and their RGB in the pictures.
CLASSES = ("blue elliptic", "blue hyperbolic", "red elliptic", "red hyperbolic")
CLASS_RGB = np.array([[0, 0, 255], [0, 200, 0], [255, 0, 0], [255, 215, 0]], dtype=np.uint8)


class Ridges:
    """Umbilics and ridge lines of a mesh (from :func:`ridges`).

    Umbilics (k of them):
        ``umbilic_positions`` (k, 3) float64 (centroid of the centre triangle),
        ``umbilic_triangle`` (k,) int32, ``umbilic_index`` (k,) float64 (+-0.5),
        ``umbilic_kind`` (k,) uint8 (0 lemon, 1 monstar, 2 star, :data:`UMBILIC_KINDS`),
        ``umbilic_ridges`` (k,) uint8 (1 or 3), ``umbilic_symmetric`` (k,) bool,
        ``umbilic_k1_minus_k2`` (k,) float64, patches as ``umbilic_patches`` (triangles) cut by
        ``umbilic_patch_offsets`` (k+1,).
    Ridge lines (L of them), flat: ``points`` (m, 3) float64 with line l's points
        ``points[offsets[l]:offsets[l+1]]``, ``offsets`` (L+1,) int64, ``point_faces`` (m,)
        int32 (a face holding each point); per line ``color`` (L,) uint8 (0 blue, 1 red),
        ``type`` (L,) uint8 (0 elliptic, 1 hyperbolic, 2 mixed), ``length``, ``strength``
        (integral of abs(k), dimensionless), ``sharpness`` (integral of abs(P/(k1-k2)) times
        the squared model size) (L,) float64, ``closed``, ``crest`` (L,) bool,
        ``line_umbilics`` (L, 2) int32 (umbilic at the first / last point or -1).
    Segments (E of them): ``segments`` (E, 2) int64 rows of ``points``, ``segment_type``,
        ``segment_class`` (0-3, :data:`CLASSES`) (E,) uint8, ``segment_line`` (E,) int32.
    ``turning_points`` (t, 3), ``purple_points`` (p, 3) float64; ``odd_triangles`` (int),
    ``model_size`` (bounding-box diagonal), ``timings_s`` (dict of seconds per stage).

    Files and pictures as the command line writes them: :meth:`write` (VTK, OBJ, PLY),
    :meth:`write_report` / :meth:`report_json` (JSON report), :meth:`render` /
    :meth:`write_png`; and :meth:`to_open3d`, :meth:`to_meshio`.
    """

    def __init__(self, result):
        self._result = result
        self.__dict__.update(result.arrays())

    def __repr__(self):
        return (f"<jetridge.Ridges: {len(self.umbilic_index)} umbilics, {len(self.color)} lines, "
                f"{len(self.points)} points>")

    def line(self, l):
        """The points (n, 3) of ridge line l (a view into :attr:`points`)."""
        return self.points[self.offsets[l]:self.offsets[l + 1]]

    def report_json(self, input="<arrays>"):
        """The JSON report of ``jetridge ridges --report`` as text; ``input`` names the mesh."""
        return self._result.report_json(str(input))

    def write_report(self, path, input="<arrays>"):
        """Write the JSON report (atomically)."""
        self._result.write_report(_path(path), str(input))

    def write(self, path, *, binary=False):
        """Write the ridge lines and umbilics as ``jetridge ridges -o`` does, by extension:
        ``.vtk`` (VTK legacy polydata), ``.obj`` (polylines with vertex colours), ``.ply``
        (vertices and edges); binary VTK / PLY when ``binary``. Lines are cut into runs of one
        colour class."""
        self._result.write(_path(path), bool(binary))

    def render(self, *, width=1200, height=900, view=None, white=False, legend=True,
               turning_points=True, purple_points=True, threads=0):
        """The picture of ``jetridge ridges --png``: the shaded mesh, the ridges in their colour
        classes and the umbilic markers, as an (height, width, 3) uint8 array.

        view: None (automatic) or (azimuth, elevation) in degrees."""
        width = _integer(width, "width", 16, 16384)
        height = _integer(height, "height", 16, 16384)
        if width * height > 1 << 26:
            raise ValueError(f"size {width}x{height}: at most 64 megapixels")
        if view is not None:
            az, el = view
            az = _number(az, "azimuth")
            el = _number(el, "elevation", -90, 90)
            view = (az, el)
        threads = _integer(threads, "threads", 0, 1024)
        return self._result.render(width, height, view, bool(white), bool(legend), bool(turning_points),
                                   bool(purple_points), threads)

    def write_png(self, path, **render_options):
        """Write :meth:`render`'s picture as PNG (atomically)."""
        path = _path(path)
        self._result.write_png(path, self.render(**render_options))

    def to_open3d(self):
        """The ridge segments as an ``open3d.geometry.LineSet`` coloured by class."""
        import open3d as o3d

        ls = o3d.geometry.LineSet()
        ls.points = o3d.utility.Vector3dVector(np.ascontiguousarray(self.points))
        ls.lines = o3d.utility.Vector2iVector(np.ascontiguousarray(self.segments, dtype=np.int32))
        ls.colors = o3d.utility.Vector3dVector(CLASS_RGB[self.segment_class].astype(np.float64) / 255)
        return ls

    def to_meshio(self):
        """The ridge segments as a ``meshio.Mesh`` with "line" cells and cell data
        ``class``, ``color``, ``type``, ``line``, ``strength``, ``sharpness`` (write it with
        ``meshio.write("ridges.vtu", mesh)``)."""
        import meshio

        seg_line = self.segment_line
        cell_data = {
            "class": [self.segment_class.astype(np.int32)],
            "color": [self.color[seg_line].astype(np.int32)],
            "type": [self.segment_type.astype(np.int32)],
            "line": [seg_line.astype(np.int32)],
            "strength": [self.strength[seg_line]],
            "sharpness": [self.sharpness[seg_line]],
        }
        return meshio.Mesh(self.points, [("line", self.segments)], cell_data=cell_data)


def ridges(V, F, *, degree=4, monge_degree=None, fit="approx", frame="pca", rings=None, neighbors=None,
           radius=None, tag=3, umbilic_patch=3.0, filter=None, threshold=None, crest=False,
           umbilic_method="auto", threads=0, max_condition=1e8, curvature=None, lenient=False,
           progress=None):
    """Ridges and umbilics of a triangle mesh (thesis ch. 5), from degree-4 jets by default.

    Parameters
    ----------
    V : array_like, float64 or float32, shape (n, 3)
    F : array_like, int32 or int64, shape (m, 3)
    degree, monge_degree, fit, frame, rings, neighbors, radius, max_condition :
        The jets, as in :func:`curvature`; ridges need degree and monge_degree >= 3.
    tag : {3, 4}, default 3
        Elliptic/hyperbolic tag: 3, the third-order rule on each triangle (§5.4.4); 4, the sign
        of P1 (blue) or P2 (red), which needs degree 4.
    umbilic_patch : float, default 3
        Umbilic patch size, a multiple of the largest 1-ring grade (§5.4.2), 0.5..100.
    filter : {None, "strength", "sharpness"}
        Drop ridge lines whose strength (integral of abs(k)) or sharpness (integral of
        abs(P/(k1-k2)) times the squared model size; needs degree 4) is below ``threshold``.
    threshold : float
        Required with ``filter``; non-negative, scale independent.
    crest : bool, default False
        Keep crest lines only (elliptic ridges of max(abs(k1), abs(k2))).
    umbilic_method : {"auto", "thesis", "regions"}, default "auto"
        Umbilics by the thesis's patches (§5.4.2) or by regions (triangle indices summing to
        the Euler characteristic, pairs made by noise cancelled); auto: regions, with the line
        significance test, when the automatic scale found noise (docs/noise.md).
    threads : int, default 0
        0: all cores.
    curvature : Curvature, optional
        Jets already computed on (V, F) (:func:`curvature`), used instead of fitting again.
    lenient : bool, default False
        Accept isolated vertices and non-manifold edges.
    progress : callable, optional
        progress(done, total) during the jets.

    Returns
    -------
    Ridges
        The same umbilics and lines as ``jetridge ridges`` on the same input, bit for bit.
    """
    fit_args = _fit_args(degree, monge_degree, fit, frame, rings, neighbors, threads, max_condition, radius)
    _choice(umbilic_method, "umbilic_method", ("auto", "thesis", "regions"))
    mdeg = fit_args[1]
    if mdeg < 3:
        raise ValueError("ridges need the third-order Monge coefficients b0, b3: degree and monge_degree >= 3")
    if isinstance(tag, bool) or tag not in (3, 4):
        raise ValueError(f"tag {tag!r}: expected 3 or 4")
    if tag == 4 and mdeg < 4:
        raise ValueError("tag 4 needs P1, P2 (fourth order): degree 4 or more and monge_degree 4")
    umbilic_patch = _number(umbilic_patch, "umbilic_patch", 0.5, 100)
    if filter is None:
        filter = "none"
    _choice(filter, "filter", ("none", "strength", "sharpness"))
    if filter != "none":
        if threshold is None:
            raise ValueError(f"filter {filter!r} needs a threshold")
        threshold = _number(threshold, "threshold", lo=0)
    elif threshold is not None:
        raise ValueError("threshold needs filter='strength' or filter='sharpness'")
    else:
        threshold = 0.0
    if filter == "sharpness" and mdeg < 4:
        raise ValueError("filter 'sharpness' needs P1, P2 (fourth order): degree 4 or more and monge_degree 4")
    if curvature is not None:
        if not isinstance(curvature, Curvature):
            raise TypeError("curvature must be a jetridge.Curvature (from jetridge.curvature)")
        curvature = curvature.data
    result = _jetridge._ridges(V, F, curvature, *fit_args, tag, umbilic_patch, filter, threshold, bool(crest),
                               umbilic_method, bool(lenient), _callable(progress))
    return Ridges(result)


from . import polysurf  # noqa: E402  (after the mesh side: it uses _path and _callable)


def view(path, V, F, *, curvature=None, ridges=None, up="z", title="jetridge", deflate=True, coarse_above=500000):
    """Write the interactive viewer of ``jetridge view``: one self-contained HTML file (WebGL,
    no network, no server) with the mesh coloured by any curvature quantity, the ridges by class
    with strength and sharpness filters, umbilics, turning and purple points, principal
    directions and the values of a clicked vertex (docs/viewer.md).

    Parameters
    ----------
    path : str or os.PathLike
        The page, ending in .html (written atomically).
    V, F : array_like
        The mesh, as for :func:`ridges`.
    curvature : Curvature, optional
        Per-vertex quantities of (V, F) (:func:`curvature`); default: fitted here with
        :func:`curvature`'s defaults. ``False``: none (shading and ridges only).
    ridges : Ridges, optional
        Ridge lines and umbilics of (V, F) (:func:`ridges`).
    up : {"x", "y", "z", "-x", "-y", "-z"}, default "z"
        The world axis drawn upward at first.
    title : str
        The page's title.
    deflate : bool, default True
        False: plain base64 arrays (a larger file).
    coarse_above : int, default 500000
        Meshes with more faces get a coarse copy (about 120 000 triangles) drawn first and while
        the view moves, as software WebGL draws a million triangles in seconds; 0: never.
    """
    path = _path(path)
    if not path.lower().endswith((".html", ".htm")):
        raise ValueError(f"{path}: the viewer's page must end in .html")
    _choice(up, "up", ("x", "y", "z", "-x", "-y", "-z"))
    if curvature is None:
        curvature = globals()["curvature"](V, F)
    if curvature is not False and not isinstance(curvature, Curvature):
        raise TypeError(f"curvature must be a jetridge.Curvature (from jetridge.curvature), not {type(curvature).__name__}")
    if ridges is not None and not isinstance(ridges, Ridges):
        raise TypeError(f"ridges must be a jetridge.Ridges (from jetridge.ridges), not {type(ridges).__name__}")
    _jetridge._view(path, V, F, None if curvature is False else curvature.data,
                    None if ridges is None else ridges._result, str(title), up, bool(deflate),
                    _integer(coarse_above, "coarse_above", 0, 4000000000, " faces (0: never)"))
