#!/usr/bin/env python3
"""The bad-input catalogue of the CLI: every case is run against the jetridge program and checked.

A case is a set of input files, a command line and the verdict it must get:
  refused   exit status 1, exactly one line on stderr ("jetridge...: ..."), nothing on stdout that
            claims success, and no output file nor temporary left in the directory;
  accepted  exit status 0, every output the command names is there, complete (a curvature CSV has
            one row per input vertex or point, a JSON report parses, an OFF has the counts it
            promises), and no temporary left.
Whatever the verdict, the program must not die of a signal (a crash, an abort, a sanitizer report
that aborts), nor run past the time limit (a hang). Cases are generated: each malformation applied
to every format and run through every command that reads it, plus the surface files of
`jetridge polysurf`, and outputs that cannot be written.

  bad_inputs.py --cli PATH                run every case; exit 1 if one fails
  bad_inputs.py --cli PATH --markdown F   also write the table of docs/bad-inputs.md to F
  bad_inputs.py --cli PATH --doc F        also check that F (docs/bad-inputs.md) lists the same cases
                                          with the same verdicts (the table and the test cannot drift)
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import random
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time

# ---------------------------------------------------------------- the base shapes

def grid(n=5, z=lambda x, y: 0.3 * x * x - 0.2 * y * y + 0.1 * x * y):
    """An n x n height-field grid over [-1, 1]^2, two triangles per cell (a valid mesh with boundary)."""
    v = []
    for j in range(n):
        for i in range(n):
            x, y = -1 + 2 * i / (n - 1), -1 + 2 * j / (n - 1)
            v.append((x, y, z(x, y)))
    f = []
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            f.append((a, a + 1, a + n + 1))
            f.append((a, a + n + 1, a + n))
    return v, f


def octahedron():
    v = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    f = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    return v, f


def num(x):
    return x if isinstance(x, str) else repr(float(x))

# ---------------------------------------------------------------- writers, one per format

def write_off(v, f, nv=None, nf=None):
    s = "OFF\n%s %s 0\n" % (nv if nv is not None else len(v), nf if nf is not None else len(f))
    s += "".join("%s %s %s\n" % tuple(num(c) for c in p) for p in v)
    s += "".join("%d %s\n" % (len(t), " ".join(str(i) for i in t)) for t in f)
    return s.encode()


def write_obj(v, f, nv=None, nf=None):
    s = "# jetridge bad-input catalogue\n"
    s += "".join("v %s %s %s\n" % tuple(num(c) for c in p) for p in v)
    s += "".join("f %s\n" % " ".join(str(i + 1 if isinstance(i, int) and i >= 0 else i) for i in t) for t in f)
    return s.encode()


def ply_header(kind, nv, nf):
    h = "ply\nformat %s 1.0\nelement vertex %s\nproperty float x\nproperty float y\nproperty float z\n" % (kind, nv)
    if nf is not None:
        h += "element face %s\nproperty list uchar int vertex_indices\n" % nf
    return h + "end_header\n"


def write_ply_ascii(v, f, nv=None, nf=None):
    s = ply_header("ascii", nv if nv is not None else len(v), nf if nf is not None else len(f))
    s += "".join("%s %s %s\n" % tuple(num(c) for c in p) for p in v)
    s += "".join("%d %s\n" % (len(t), " ".join(str(i) for i in t)) for t in f)
    return s.encode()


def fval(c):
    return float(c) if not isinstance(c, str) else float(c.replace("1e400", "inf"))


def write_ply_binary(v, f, nv=None, nf=None):
    s = ply_header("binary_little_endian", nv if nv is not None else len(v), nf if nf is not None else len(f)).encode()
    s += b"".join(struct.pack("<3f", *(fval(c) for c in p)) for p in v)
    s += b"".join(struct.pack("<B", len(t)) + struct.pack("<%di" % len(t), *t) for t in f)
    return s


def write_stl_ascii(v, f, nv=None, nf=None):
    s = "solid catalogue\n"
    for t in f:
        s += " facet normal 0 0 0\n  outer loop\n"
        s += "".join("   vertex %s %s %s\n" % tuple(num(c) for c in v[i]) for i in t)
        s += "  endloop\n endfacet\n"
    return (s + "endsolid catalogue\n").encode()


def write_stl_binary(v, f, nv=None, nf=None):
    s = b"\0" * 80 + struct.pack("<I", nf if nf is not None else len(f))
    for t in f:
        s += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *(fval(c) for c in v[i])) for i in t) + b"\0\0"
    return s


def write_xyz(v, f=None, nv=None, nf=None):
    return "".join("%s %s %s\n" % tuple(num(c) for c in p) for p in v).encode()


MESH_FORMATS = {
    "OFF": ("off", write_off),
    "OBJ": ("obj", write_obj),
    "PLY ascii": ("ply", write_ply_ascii),
    "PLY binary": ("ply", write_ply_binary),
    "STL ascii": ("stl", write_stl_ascii),
    "STL binary": ("stl", write_stl_binary),
}

# ---------------------------------------------------------------- cases

class Case:
    def __init__(self, group, what, files, args, verdict, outputs=(), vertices=None, word=None, timeout=60):
        self.group, self.what, self.files, self.args = group, what, files, args
        self.verdict, self.outputs, self.vertices, self.word, self.timeout = verdict, list(outputs), vertices, word, timeout
        self.result = None  # (status, one-line summary of what it got, failure or None, seconds)

    def key(self):
        return "%s: %s: %s" % (self.group, self.what, " ".join(self.args))


def random_bytes(n, seed):
    return random.Random(seed).randbytes(n)


def mesh_variants(fmt, ext, write):
    """(what, bytes, verdict, vertices when accepted, word of the refusal) for one mesh format."""
    v, f = grid()
    ov, of = octahedron()
    good = write(v, f)
    yield "a valid 5 x 5 grid", good, "accepted", len(v), None
    yield "a closed octahedron", write(ov, of), "accepted", len(ov), None
    yield "empty file", b"", "refused", None, "empty"
    yield "whitespace only", b" \n\t\n  \n", "refused", None, None
    for seed, n in ((1, 64), (2, 4096)):
        yield "%d random bytes (seed %d)" % (n, seed), random_bytes(n, seed), "refused", None, None
    yield "random printable text", "".join(random.Random(3).choice("0123456789 .-+eE\nfvOFFply") for _ in range(2000)).encode(), "refused", None, None
    cut = len(good) // 2
    if ext != "obj":  # an OBJ cut between two lines is a smaller valid file; cut mid-number below
        yield "truncated at half", good[:cut], "refused", None, None
    # STL ascii: the cut falls in the name after "endsolid", every facet is whole
    yield "truncated in the last element", good[:-7], "accepted" if fmt == "STL ascii" else "refused", len(v), None
    # OBJ skips statements it does not know (as every OBJ reader does): a one-point cloud
    yield "valid header, then random bytes", good[: good.find(b"\n", 40) + 1] + random_bytes(300, 4), \
        "accepted" if ext == "obj" else "refused", 1, None
    if fmt == "STL binary":
        yield "facet count 2^32 - 1 (file of 2 facets)", write(v, f[:2], nf=2**32 - 1), "refused", None, None
        yield "facet count 0 with facets following", write(v, f, nf=0), "refused", None, None
    elif ext in ("off", "ply"):
        yield "vertex count 10^12", write(v, f, nv=10**12), "refused", None, None
        yield "face count 10^12", write(v, f, nf=10**12), "refused", None, None
        yield "vertex count -1", write(v, f, nv=-1), "refused", None, None
        yield "vertex count 1e3 (not an integer)", write(v, f, nv="1e3"), "refused", None, None
        yield "zero vertices, zero faces", write([], [], nv=0, nf=0), "refused", None, None
    for bad in ("nan", "inf", "-inf", "1e400"):
        if fmt in ("PLY binary", "STL binary") and bad == "1e400":
            continue  # a float cannot hold it: the same bytes as inf
        w = [list(p) for p in v]
        w[7][1] = bad
        yield "a coordinate %s" % bad, write(w, f), "refused", None, None
    w = [list(p) for p in v]
    w[3][0] = "1.0x" if ext not in ("ply",) or fmt == "PLY ascii" else w[3][0]
    if fmt not in ("PLY binary", "STL binary"):
        yield "a coordinate 1.0x", write(w, f), "refused", None, None
        # OpenMesh's readers (all but OFF) store single precision
        yield "a coordinate 1e308 (finite, huge)", write([[1e308 * (i % 3 == 0) + p[0], p[1], p[2]] for i, p in enumerate(v)], f), \
            "accepted" if ext == "off" else "refused", len(v), None
        yield "coordinates scaled by 1e-300", write([[c * 1e-300 for c in p] for p in v], f), \
            "accepted" if ext == "off" else "refused", len(v), None
    else:
        yield "coordinates scaled by 1e-30 (single precision)", write([[c * 1e-30 for c in p] for p in v], f), "accepted", len(v), None
    if ext != "stl":  # STL has no indices
        yield "a face index = vertex count", write(v, f[:-1] + [(0, 1, len(v))]), "refused", None, "range"
        yield "a face index -1", write(v, f[:-1] + [(0, 1, -1)]) if ext != "obj" else write_obj(v, f[:-1]) + b"f 1 2 -100\n", "refused", None, "range"
        yield "a face index 2^31", write(v, f[:-1] + [(0, 1, 2**31)]) if fmt != "PLY binary" else write(v, f[:-1] + [(0, 1, -2**31)]), "refused", None, None
        yield "a face with 2 corners", write(v, f + [(0, 1)]), "refused", None, None
        # a face of no area whose corners are in other faces
        # OFF and PLY refuse it by name; OBJ's reader (OpenMesh) drops the face
        yield "a face with a repeated corner (a, a, b)", write(v, f + [(0, 0, 12)]), "accepted" if ext == "obj" else "refused", len(v), None
        yield "an isolated vertex", write(v + [(5, 5, 5)], f), "refused", None, None
        yield "non-manifold edge (3 faces on one edge)", write(v + [(-1.0, -1.0, 1.0)], f + [(0, 6, len(v))]), "refused", None, None
        yield "a quad face (4 corners)", write(v + [(2, -1, 0), (2, 1, 0)], f + [(4, len(v), len(v) + 1, 24)]), "accepted", len(v) + 2, None
    yield "duplicate vertices (two copies of the grid side by side)", write(v + [(x + 3, y, z) for x, y, z in v], f + [tuple(i + len(v) for i in t) for t in f]), "accepted", 2 * len(v), None
    yield "a coplanar grid (z = 0)", write(*grid(z=lambda x, y: 0.0)), "accepted", len(v), None
    yield "a single triangle", write([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)]), "accepted", 3, None
    yield "a degenerate triangle (3 collinear corners)", write([(0, 0, 0), (1, 0, 0), (2, 0, 0)], [(0, 1, 2)]), "accepted", 3, None
    # STL corners are merged by position: one vertex, which ridges cannot make a surface of
    yield "all vertices at one point", write([(1, 1, 1)] * len(v), f), "accepted", 1 if ext == "stl" else len(v), None


def cloud_variants():
    v, _ = grid(6)
    good = write_xyz(v)
    yield "a valid cloud of 36 points", good, "accepted", len(v), None
    yield "empty file", b"", "refused", None, "empty"
    yield "whitespace only", b" \n\n\t\n", "refused", None, None
    yield "64 random bytes", random_bytes(64, 5), "refused", None, None
    yield "4096 random bytes", random_bytes(4096, 6), "refused", None, None
    yield "a point with 2 columns", good + b"1 2\n", "refused", None, None
    yield "a point with 4 columns", good + b"1 2 3 4\n", "refused", None, None
    yield "a coordinate nan", good + b"nan 0 0\n", "refused", None, None
    yield "a coordinate inf", good + b"0 inf 0\n", "refused", None, None
    yield "a coordinate 1e400", good + b"0 0 1e400\n", "refused", None, None
    yield "a word instead of a number", good + b"one 0 0\n", "refused", None, None
    yield "a non-finite normal (6 columns)", b"".join(b"%s 0 0 1\n" % l for l in good.splitlines()[:-1]) + b"0 0 0 nan 0 1\n", "refused", None, None
    yield "truncated in the last line", good[:-3], "accepted", len(v), None
    yield "1 point", b"0 0 0\n", "accepted", 1, None
    yield "2 points", b"0 0 0\n1 0 0\n", "accepted", 2, None
    yield "3 collinear points", b"0 0 0\n1 0 0\n2 0 0\n", "accepted", 3, None
    yield "duplicate points (every point twice)", good + good, "accepted", 2 * len(v), None
    yield "a coplanar cloud (z = 0)", write_xyz(grid(6, z=lambda x, y: 0.0)[0]), "accepted", len(v), None
    yield "all points at one position", b"1 2 3\n" * 20, "accepted", 20, None


# Inputs read whole where no vertex can get curvatures (too few points around each, all on a line or
# at one point, or beyond double range once centred): curvature and ridges refuse them, saying so
# (view still draws what there is: the shading).
UNFITTABLE = ("a closed octahedron", "a degenerate triangle (3 collinear corners)", "a single triangle",
              "all vertices at one point", "a coordinate 1e308 (finite, huge)", "valid header, then random bytes",
              "1 point", "2 points", "3 collinear points", "all points at one position")


def mesh_cases():
    for fmt, (ext, write) in MESH_FORMATS.items():
        for what, data, verdict, vertices, word in mesh_variants(fmt, ext, write):
            name = "in." + ext
            cverdict = "refused" if what in UNFITTABLE else verdict
            yield Case(fmt, what, {name: data}, ["curvature", name, "-o", "out.csv", "-q"], cverdict, ["out.csv"], vertices, word)
            # a one-point "mesh" has no surface for ridges, and view needs faces
            one_point = (ext == "stl" and what == "all vertices at one point") or (ext == "obj" and "random bytes" in what)
            rverdict = "refused" if one_point else verdict
            yield Case(fmt, what, {name: data}, ["ridges", name, "-o", "lines.vtk", "--report", "report.json", "-q"],
                       "refused" if what in UNFITTABLE else rverdict, ["lines.vtk", "report.json"], vertices, word)
            if fmt in ("OFF", "OBJ"):  # view reads with the same reader as the others: two formats are enough
                yield Case(fmt, what, {name: data}, ["view", name, "-o", "view.html", "-q"], rverdict, ["view.html"], vertices, word)
    for what, data, verdict, vertices, word in cloud_variants():
        yield Case("XYZ", what, {"in.xyz": data}, ["curvature", "in.xyz", "-o", "out.csv", "-q"],
                   "refused" if what in UNFITTABLE else verdict, ["out.csv"], vertices, word)
        # ridges needs a surface through the points: 4 points at least, not all on a plane
        flat = what.startswith(("1 point", "2 points", "3 collinear", "a coplanar", "all points"))
        yield Case("XYZ", what, {"in.xyz": data}, ["ridges", "in.xyz", "--report", "report.json", "-q"],
                   "refused" if flat else verdict, ["report.json"], vertices, word)


def file_cases():
    v, f = grid()
    good = write_off(v, f)
    yield Case("files", "no such file", {}, ["curvature", "missing.off", "-o", "out.csv"], "refused", word="no such file")
    yield Case("files", "a directory as input", {"dir.off/x": b""}, ["curvature", "dir.off", "-o", "out.csv"], "refused")
    yield Case("files", "unknown extension", {"in.stp": good}, ["curvature", "in.stp", "-o", "out.csv"], "refused", word="extension")
    yield Case("files", "no extension", {"in": good}, ["ridges", "in", "--report", "r.json"], "refused", word="extension")
    yield Case("files", "upper-case extension", {"in.OFF": good}, ["curvature", "in.OFF", "-o", "out.csv", "-q"], "accepted", ["out.csv"], len(v))
    yield Case("files", "an OFF file named .ply", {"in.ply": good}, ["curvature", "in.ply", "-o", "out.csv"], "refused")
    yield Case("files", "a PLY file named .off", {"in.off": write_ply_ascii(v, f)}, ["curvature", "in.off", "-o", "out.csv"], "refused")
    yield Case("files", "a NUL byte in the header", {"in.off": b"OFF\0\n" + good[4:]}, ["curvature", "in.off", "-o", "out.csv"], "refused")
    yield Case("files", "CRLF line ends", {"in.off": good.replace(b"\n", b"\r\n")}, ["curvature", "in.off", "-o", "out.csv", "-q"], "accepted", ["out.csv"], len(v))
    yield Case("files", "a UTF-8 byte-order mark", {"in.off": b"\xef\xbb\xbf" + good}, ["curvature", "in.off", "-o", "out.csv"], "refused")
    for version in ("x", "1e999", "/1.0", "nan", "2.0", "\0"):
        data = ply_header("ascii", 3, None).replace("1.0", version).encode() + b"0 0 0\n1 0 0\n0 1 0\n"
        yield Case("PLY format line", "format version %r" % version, {"in.ply": data}, ["ridges", "in.ply", "--report", "r.json"],
                   "refused", word="version", timeout=10)
    for fmt in ("binary_big_endian", "binary_middle_endian", "ASCII"):
        data = ply_header("ascii", 3, None).replace("ascii", fmt).encode() + b"0 0 0\n1 0 0\n0 1 0\n"
        yield Case("PLY format line", "format %s" % fmt, {"in.ply": data}, ["curvature", "in.ply", "-o", "out.csv", "-q"],
                   "refused", ["out.csv"], 3)  # big endian: the ascii body is too short for it
    ply = ply_header("ascii", len(v), len(f))
    for what, header in (("no end_header", ply.replace("end_header\n", "")),
                         ("property of unknown type", ply.replace("float y", "float128 y")),
                         ("no z property", ply.replace("property float z\n", "")),
                         ("list count type float", ply.replace("list uchar int", "list float int")),
                         ("element of 10^18 items with no property", ply.replace("end_header", "element junk 1000000000000000000\nend_header")),
                         ("comment before format", ply.replace("ply\n", "ply\ncomment first\n"))):
        data = header.encode() + write_ply_ascii(v, f)[len(ply):]
        yield Case("PLY header", what, {"in.ply": data}, ["curvature", "in.ply", "-o", "out.csv"], "refused")
    idx = b"".join(b"f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in f)
    verts = b"".join(b"v %r %r %r\n" % p for p in v)
    for what, face in (("index 2^31", b"f 1 2 2147483648\n"), ("index 2^32 + 3", b"f 1 2 4294967299\n"),
                       ("index 10^30", b"f 1 2 1000000000000000000000000000000\n"), ("index 0", b"f 0 1 2\n"),
                       ("index 1.5", b"f 1 2 3.5\n")):
        yield Case("OBJ indices", what, {"in.obj": verts + idx + face}, ["curvature", "in.obj", "-o", "out.csv"], "refused")
    yield Case("OBJ indices", "negative (relative) indices", {"in.obj": verts + idx.replace(b"f 1 2 8\n", b"f -25 -24 -18\n")},
               ["curvature", "in.obj", "-o", "out.csv", "-q"], "accepted", ["out.csv"], len(v))
    yield Case("OBJ indices", "faces only, no vertices", {"in.obj": idx}, ["curvature", "in.obj", "-o", "out.csv"], "refused")
    # texture indices are not used: only their syntax and range are checked
    yield Case("OBJ indices", "v/vt with no texture coordinates", {"in.obj": verts + idx + b"f 7/99 8/99 13/99\n"},
               ["curvature", "in.obj", "-o", "out.csv", "-q"], "refused")
    yield Case("OBJ indices", "vertices only (read as a cloud)", {"in.obj": verts}, ["curvature", "in.obj", "-o", "out.csv", "-q"],
               "accepted", ["out.csv"], len(v))


def output_cases():
    v, f = grid()
    good = {"in.off": write_off(v, f)}
    yield Case("outputs", "-o in a missing directory", good, ["curvature", "in.off", "-o", "no/such/dir/out.csv"], "refused", word="no directory")
    yield Case("outputs", "-o under /proc", good, ["curvature", "in.off", "-o", "/proc/out.csv"], "refused")
    yield Case("outputs", "-o an existing directory", dict(good, **{"out.csv/x": b""}), ["curvature", "in.off", "-o", "out.csv"], "refused")
    yield Case("outputs", "-o with an unknown extension", good, ["curvature", "in.off", "-o", "out.txt"], "refused")
    yield Case("outputs", "-o the input itself", good, ["curvature", "in.off", "-o", "in.off"], "refused")
    yield Case("outputs", "ridges --report in a missing directory", good, ["ridges", "in.off", "-o", "l.vtk", "--report", "no/r.json"], "refused")
    yield Case("outputs", "ridges --png (the third output) in a missing directory", good,
               ["ridges", "in.off", "-o", "l.vtk", "--report", "r.json", "--png", "no/p.png"], "refused")
    yield Case("outputs", "ridges -o with an unknown extension", good, ["ridges", "in.off", "-o", "l.csv"], "refused")
    yield Case("outputs", "view -o in a missing directory", good, ["view", "in.off", "-o", "no/v.html"], "refused")
    yield Case("outputs", "generate -o in a missing directory", {}, ["generate", "torus", "-o", "no/t.off"], "refused")
    yield Case("outputs", "generate -o /dev/full", {}, ["generate", "torus", "-o", "/dev/full"], "refused")
    yield Case("outputs", "polysurf curve -o in a missing directory", {"s.surf": b"domain -1 1 -1 1\nheight u^2 + v^3\n"},
               ["polysurf", "curve", "s.surf", "-o", "no/p.txt"], "refused")


SURFACES = [
    # (what, text, verdict, word)
    ("a valid height", "domain -1 1 -1 1\nheight u^2/2 + v^3/3 + u*v^2\n", "accepted", None),
    ("a valid parametrization", "domain -1 1 -1 1\nx u\ny v\nz u^3 - 3*u*v^2\n", "accepted", None),
    ("empty file", "", "refused", None),
    ("only a comment", "# nothing\n", "refused", None),
    ("64 random bytes", None, "refused", None),
    ("a NUL byte", "domain -1 1 -1 1\nheight u\0^2\n", "refused", None),
    ("non-ASCII", "domain -1 1 -1 1\nheight u\u00b2\n", "refused", None),
    ("no domain", "height u^2 + v^2\n", "refused", None),
    ("domain with 3 numbers", "domain -1 1 -1\nheight u^2\n", "refused", None),
    ("empty domain (u0 = u1)", "domain 1 1 -1 1\nheight u^2\n", "refused", None),
    ("reversed domain", "domain 1 -1 -1 1\nheight u^2\n", "refused", None),
    ("domain 0 1e999 0 1", "domain 0 1e999 0 1\nheight u^2 + v^3\n", "refused", "domain"),
    ("domain 1e999/1e-999", "domain 0 1e999/1e-999 0 1\nheight u^2 + v^3\n", "refused", "domain"),
    ("domain -1e-999", "domain -1e-999 1 0 1\nheight u^2 + v^3\n", "refused", "domain"),
    ("domain 2^65", "domain 0 36893488147419103232 0 1\nheight u^2 + v^3\n", "refused", "domain"),
    ("domain nan", "domain nan 1 0 1\nheight u^2\n", "refused", None),
    ("domain inf", "domain 0 inf 0 1\nheight u^2\n", "refused", None),
    ("degree 40", "domain -1 1 -1 1\nheight u^40\n", "refused", "degree"),
    ("degree 40 by a product", "domain -1 1 -1 1\nheight (u+v)^20*(u-v)^20\n", "refused", "degree"),
    ("exponent 2^100000", "domain -1 1 -1 1\nheight 2^100000*u^2\n", "refused", None),
    ("exponent -1", "domain -1 1 -1 1\nheight u^-1\n", "refused", None),
    ("exponent 1.5", "domain -1 1 -1 1\nheight u^1.5\n", "refused", None),
    ("chained powers", "domain -1 1 -1 1\nheight u^2^3\n", "refused", None),
    ("coefficient (10^999)^20", "domain -1 1 -1 1\nheight (10^999)^20*u^2\n", "refused", None),
    ("coefficient 1e5000", "domain -1 1 -1 1\nheight 1e5000*u^2\n", "refused", None),
    ("coefficient 1e999*1e999*...", "domain -1 1 -1 1\nheight " + "*".join(["1e999"] * 6) + "*u^2\n", "refused", None),
    ("quotient u/1e999/1e999/1e999/1e999", "domain -1 1 -1 1\nheight u^2/1e999/1e999/1e999/1e999\n", "refused", None),
    ("division by zero", "domain -1 1 -1 1\nheight u^2/0\n", "refused", None),
    ("division by a polynomial", "domain -1 1 -1 1\nheight u^2/v\n", "refused", None),
    ("a literal of 1001 digits", "domain -1 1 -1 1\nheight " + "1" * 1001 + "*u^2\n", "refused", None),
    ("nesting of 300 parentheses", "domain -1 1 -1 1\nheight " + "(" * 300 + "u" + ")" * 300 + "\n", "refused", None),
    ("unbalanced parentheses", "domain -1 1 -1 1\nheight (u^2 + v\n", "refused", None),
    ("implicit product", "domain -1 1 -1 1\nheight 2u^2\n", "refused", None),
    ("unknown variable", "domain -1 1 -1 1\nheight u^2 + w\n", "refused", None),
    ("unknown statement", "domain -1 1 -1 1\nsurface u^2\n", "refused", None),
    ("height and x together", "domain -1 1 -1 1\nheight u^2\nx u\n", "refused", None),
    ("x and y without z", "domain -1 1 -1 1\nx u\ny v\n", "refused", None),
    ("two heights", "domain -1 1 -1 1\nheight u^2\nheight v^2\n", "refused", None),
    ("constant parametrization", "domain -1 1 -1 1\nx 1\ny 2\nz 3\n", "refused", "degenerate"),
    ("a plane (height 0)", "domain -1 1 -1 1\nheight 0\n", "refused", "umbilic"),
    ("a cylinder (height u^2)", "domain -1 1 -1 1\nheight u^2\n", "refused", "vanishes"),
    ("a parametrization of rank 1 everywhere", "domain -1 1 -1 1\nx u + v\ny u + v\nz (u + v)^2\n", "refused", "degenerate"),
    ("singular inside the domain (x u^3)", "domain -1 1 -1 1\nx u^3\ny v\nz u^2 + v^3\n", "accepted", None),
    ("singular at a corner (x u^3, y v^3)", "domain 0 1 0 1\nx u^3\ny v^3\nz u^2 + v^2\n", "accepted", None),
    ("Bezier of wrong degree", "bezier 2 2\n0 0 0\n", "refused", None),
    ("Bezier with too few control points", "bezier 1 1\n0 0 0\n1 0 0\n0 1 0\n", "refused", None),
    ("Bezier degree 40", "bezier 40 1\n0 0 0\n", "refused", None),
    ("a 100 kB text of u/3*3", "domain -1 1 -1 1\nheight u^2" + "/3*3" * 25000 + " + v^3\n", "accepted", None),
    ("a 100 kB text of /2 (coefficient limit)", "domain -1 1 -1 1\nheight u^2" + "/2" * 50000 + "\n", "refused", None),
]


def surface_cases():
    for what, text, verdict, word in SURFACES:
        data = random_bytes(64, 7) if text is None else text.encode()
        files = {"s.surf": data}
        yield Case("surface", what, files, ["polysurf", "curve", "s.surf", "-o", "p.txt", "--check", "none"], verdict, ["p.txt"], word=word)
        yield Case("surface", what, files, ["polysurf", "plot", "s.surf", "-n", "8", "-o", "p.png"], verdict, ["p.png"], word=word)
    for limit in ("nan", "inf", "-1", "0", "1e308", "ten"):
        yield Case("time limit", "--time-limit %s" % limit, {"s.surf": SURFACES[0][1].encode()},
                   ["polysurf", "curve", "s.surf", "-o", "p.txt", "--time-limit", limit], "refused", word="time-limit")


def all_cases():
    return list(mesh_cases()) + list(file_cases()) + list(output_cases()) + list(surface_cases())

# ---------------------------------------------------------------- running and checking

TEMP = re.compile(r"\.tmp-")


def run_case(cli, case):
    root = tempfile.mkdtemp(prefix="jetridge-bad-")
    try:
        for name, data in case.files.items():
            path = os.path.join(root, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as fh:
                fh.write(data)
        before = set(walk(root))
        start = time.monotonic()
        try:
            p = subprocess.run([cli] + case.args, cwd=root, stdin=subprocess.DEVNULL, capture_output=True,
                               timeout=case.timeout)
        except subprocess.TimeoutExpired:
            return ("timeout", "no end within %d s" % case.timeout, "hang (timeout)", case.timeout)
        seconds = time.monotonic() - start
        err = p.stderr.decode("utf-8", "replace")
        after = set(walk(root))
        return judge(case, root, p.returncode, err, before, after, seconds)
    finally:
        for dirpath, dirs, files in os.walk(root):
            for n in dirs + files:
                try:
                    os.chmod(os.path.join(dirpath, n), 0o700)
                except OSError:
                    pass
        shutil.rmtree(root, ignore_errors=True)


def walk(root):
    for dirpath, dirs, files in os.walk(root):
        for n in files:
            yield os.path.relpath(os.path.join(dirpath, n), root)


def judge(case, root, status, err, before, after, seconds):
    new = sorted(after - before)
    temps = [n for n in after if TEMP.search(n)]
    if status < 0:
        return (status, "killed by signal %d" % -status, "crash (signal %s)" % signal.Signals(-status).name, seconds)
    lines = [l for l in err.splitlines() if l.strip() and ": warning: " not in l]
    warnings = [l for l in err.splitlines() if ": warning: " in l]
    if temps:
        return (status, "left " + ", ".join(temps), "temporary left behind", seconds)
    if status != 0:
        got = lines[0] if lines else "(no message)"
        if len(lines) != 1:
            return (status, got, "error of %d lines, not one" % len(lines), seconds)
        if not got.startswith("jetridge"):
            return (status, got, "error not starting with 'jetridge'", seconds)
        if status != 1:
            return (status, got, "exit status %d, not 1" % status, seconds)
        if new:
            return (status, got, "refused but wrote " + ", ".join(new), seconds)
        if case.verdict != "refused":
            return (status, got, "refused, expected accepted", seconds)
        if case.word and case.word.lower() not in got.lower():
            return (status, got, "message lacks %r" % case.word, seconds)
        return (status, got, None, seconds)
    # accepted
    missing = [o for o in case.outputs if not os.path.isfile(os.path.join(root, o))]
    if missing:
        return (0, "exit 0", "accepted but did not write " + ", ".join(missing), seconds)
    got, problem = sane_outputs(case, root)
    if warnings:
        got += "; warns: " + warnings[0]
    if problem is None and case.verdict != "accepted":
        problem = "accepted, expected refused"
    return (0, got, problem, seconds)


def sane_outputs(case, root):
    """What the outputs hold, and a problem if they are not complete."""
    said = []
    for o in case.outputs:
        path = os.path.join(root, o)
        if os.path.getsize(path) == 0:
            return "empty " + o, "empty output " + o
        if o.endswith(".csv"):
            with open(path, newline="") as fh:
                rows = list(csv.reader(fh))
            header, rows = rows[0], rows[1:]
            if case.vertices is not None and len(rows) != case.vertices:
                return "%d rows" % len(rows), "%s has %d rows for %d vertices" % (o, len(rows), case.vertices)
            flags = [int(r[-1]) for r in rows if r and r[-1].isdigit()]
            failed, lowered = sum(1 for x in flags if x & 8), sum(1 for x in flags if x & 1)
            kcol = header.index("k1") if "k1" in header else None
            finite = sum(1 for r in rows if kcol is not None and math.isfinite(float(r[kcol])))
            said.append("%d rows, k1 finite at %d, %d failed, %d of lowered degree" % (len(rows), finite, failed, lowered))
        elif o.endswith(".json"):
            try:
                with open(path) as fh:
                    j = json.load(fh)
            except ValueError as e:
                return "bad JSON", "%s does not parse: %s" % (o, e)
            if "umbilics" in j:
                nv = j.get("vertices")
                if case.vertices is not None and nv != case.vertices:
                    return "%s vertices" % nv, "%s has %s vertices for %d in the input" % (o, nv, case.vertices)
                said.append("%s vertices, %d umbilics, %d ridge lines" % (nv, len(j["umbilics"]), len(j.get("ridge_lines", []))))
            else:
                said.append(o + " written")
        elif o.endswith(".vtk"):
            with open(path, "rb") as fh:
                head = fh.read(200)
            if not head.startswith(b"# vtk DataFile"):
                return "bad VTK", o + " is not a VTK file"
        elif o.endswith(".png"):
            with open(path, "rb") as fh:
                if fh.read(8) != b"\x89PNG\r\n\x1a\n":
                    return "bad PNG", o + " is not a PNG"
            said.append("PNG written")
        elif o.endswith(".html"):
            with open(path, "rb") as fh:
                data = fh.read()
            if b"</html>" not in data[-200:]:
                return "cut HTML", o + " does not end with </html>"
            said.append("page written")
        elif o.endswith(".txt"):
            with open(path) as fh:
                text = fh.read()
            if not text.endswith("\n") or not text.strip():
                return "cut text", o + " is empty or cut"
            said.append("P of %d terms" % (text.count("+") + text.count("-") + 1))
    return "; ".join(said) or "accepted", None


def run_all(cli, cases, jobs):
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(run_case, cli, c): c for c in cases}
        for fut in concurrent.futures.as_completed(futures):
            futures[fut].result = fut.result()


def cell(s):
    s = s.replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ")
    return s if len(s) <= 160 else s[:157] + "..."


def markdown(cases):
    refused = sum(1 for c in cases if c.result[0] != 0)
    out = ["| # | Input | Command | Verdict | What it gets |", "|---|---|---|---|---|"]
    for i, c in enumerate(cases, 1):
        status, got, problem, _ = c.result
        verdict = ("refused" if status != 0 else "accepted") if problem is None else "FAILS: " + problem
        out.append("| %d | %s: %s | `jetridge %s` | %s | %s |" % (i, c.group, cell(c.what), cell(" ".join(c.args)), verdict, cell(got)))
    return "\n".join(out) + "\n", refused


BEGIN, END = "<!-- table generated by tests/robustness/bad_inputs.py -->", "<!-- end of the table -->"


def summary_line(cases, refused):
    return ("%d cases: %d refused with one line and no output, %d accepted with complete outputs; "
            "none crashed, hung or left a temporary." % (len(cases), refused, len(cases) - refused))


def doc_rows(path):
    rows = []
    with open(path) as fh:
        for line in fh:
            m = re.match(r"\| (\d+) \| (.*?) \| `jetridge (.*?)` \| (\w+) \|", line)
            if m:
                rows.append((m.group(2), m.group(3), m.group(4)))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", required=True, help="the jetridge program")
    ap.add_argument("--markdown", help="write the table here")
    ap.add_argument("--doc", help="check that this document's table lists the same cases and verdicts")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("-k", help="only the cases whose description contains this")
    ap.add_argument("-v", action="store_true", help="print every case")
    a = ap.parse_args()
    a.cli = os.path.abspath(a.cli)  # the cases run in their own directories
    cases = all_cases()
    if a.k:
        cases = [c for c in cases if a.k in c.key()]
    # Sanitized programs are slower: more time before a run counts as a hang.
    if os.environ.get("JETRIDGE_SANITIZED"):
        for c in cases:
            c.timeout *= 4
    start = time.monotonic()
    run_all(a.cli, cases, a.jobs)
    failures = [c for c in cases if c.result[2] is not None]
    for c in cases:
        if a.v or c.result[2] is not None:
            print("%s %s\n    -> exit %s, %.2f s: %s" % ("FAIL" if c.result[2] else "ok  ", c.key(), c.result[0], c.result[3],
                                                     c.result[1] + ("  [" + c.result[2] + "]" if c.result[2] else "")))
    table, refused = markdown(cases)
    if a.markdown:  # the table between the document's two markers (or the whole file when it has none)
        text = open(a.markdown).read() if os.path.exists(a.markdown) else ""
        begin, end = text.find(BEGIN), text.find(END)
        if begin >= 0 and end > begin:
            text = text[: begin + len(BEGIN)] + "\n" + summary_line(cases, refused) + "\n\n" + table + text[end:]
        else:
            text = table
        with open(a.markdown, "w") as fh:
            fh.write(text)
    drift = []
    if a.doc and not a.k:
        mine = [(("%s: %s" % (c.group, cell(c.what))), cell(" ".join(c.args)),
                 ("refused" if c.result[0] != 0 else "accepted")) for c in cases]
        theirs = doc_rows(a.doc)
        if mine != theirs:
            drift = [m for m in mine if m not in theirs] + [t for t in theirs if t not in mine]
            print("%s does not list the cases and verdicts of this script (%d rows differ, first: %s); "
                  "regenerate it with --markdown" % (a.doc, len(drift), drift[:1]))
    print("%d cases: %d refused, %d accepted, %d failures, %.0f s" % (len(cases), refused, len(cases) - refused,
                                                                     len(failures), time.monotonic() - start))
    return 1 if failures or drift else 0


if __name__ == "__main__":
    sys.exit(main())
