"""The package gives the command line's results bit for bit on the same input."""
import json
import re
from fractions import Fraction

import numpy as np
import pytest

import jetridge
from jetridge import polysurf
from conftest import ROOT


def test_version_is_the_projects():
    text = (ROOT / "CMakeLists.txt").read_text()
    assert f"project(jetridge VERSION {jetridge.__version__} " in text


def test_curvature_on_a_mesh(cli, bezier_off, tmp_path):
    cli("curvature", bezier_off, "-o", tmp_path / "cli.csv", "-q")
    V, F = jetridge.read_mesh(bezier_off)
    assert V.shape == (2601, 3) and V.dtype == np.float64 and F.dtype == np.int32
    q = jetridge.curvature(V, F)
    jetridge.write_curvature(tmp_path / "py.csv", V, q)
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    # The numbers themselves, read back from the command's file (shortest round-trip decimals).
    table = np.genfromtxt(tmp_path / "cli.csv", delimiter=",", names=True)
    assert np.array_equal(table["k1"], q.k1) and np.array_equal(table["c4"], q.c[:, 4])
    assert np.array_equal(table["nz"], q.normal[:, 2]) and np.array_equal(table["flags"], q.flags)


def test_curvature_options_on_a_mesh(cli, bezier_off, tmp_path):
    cli("curvature", bezier_off, "-o", tmp_path / "cli.ply", "-q", "--degree", 3, "--fit", "interp", "--frame",
        "axis", "--threads", 1)
    V, F = jetridge.read_mesh(bezier_off)
    q = jetridge.curvature(V, F, degree=3, fit="interp", frame="axis", threads=1)
    jetridge.write_curvature(tmp_path / "py.ply", V, q, F)
    assert (tmp_path / "py.ply").read_bytes() == (tmp_path / "cli.ply").read_bytes()
    assert q.degree.max() == 3 and np.all(np.isnan(q.c)) and not np.isnan(q.b[q.degree == 3]).any()


def test_curvature_on_a_point_cloud(cli, bezier_off, tmp_path):
    V, _ = jetridge.read_mesh(bezier_off)
    np.savetxt(tmp_path / "cloud.xyz", V, fmt="%.17g")
    cli("curvature", tmp_path / "cloud.xyz", "-o", tmp_path / "cli.csv", "-q", "--neighbors", 30)
    P, N = jetridge.read_points(tmp_path / "cloud.xyz")
    assert N is None and np.array_equal(P, V)
    q = jetridge.curvature(P, neighbors=30)
    jetridge.write_curvature(tmp_path / "py.csv", P, q)
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()


def _report(text):
    r = json.loads(text)
    r.pop("timings_s")
    r.pop("input")
    return r


def _same_ridges(cli, mesh, tmp_path, cli_args=(), **kwargs):
    cli("ridges", mesh, "-o", tmp_path / "cli.vtk", "--report", tmp_path / "cli.json", "-q", *cli_args)
    V, F = jetridge.read_mesh(mesh)
    r = jetridge.ridges(V, F, **kwargs)
    r.write(tmp_path / "py.vtk")
    assert (tmp_path / "py.vtk").read_bytes() == (tmp_path / "cli.vtk").read_bytes()
    expected = _report((tmp_path / "cli.json").read_text())
    assert _report(r.report_json()) == expected
    # The arrays are the report's numbers.
    assert len(r.umbilic_index) == len(expected["umbilics"])
    for k, u in enumerate(expected["umbilics"]):
        assert list(r.umbilic_positions[k]) == u["position"] and r.umbilic_index[k] == u["index"]
        assert jetridge.UMBILIC_KINDS[r.umbilic_kind[k]] == u["type"] and r.umbilic_ridges[k] == u["ridges"]
    assert len(r.offsets) == len(expected["ridge_lines"]) + 1
    for l, line in enumerate(expected["ridge_lines"]):
        assert r.line(l).tolist() == line["points"]
        assert jetridge.COLORS[r.color[l]] == line["color"] and r.strength[l] == line["strength"]
        assert r.sharpness[l] == line["sharpness"] and r.length[l] == line["length"]
    assert r.turning_points.tolist() == expected["turning_points"]
    assert r.purple_points.tolist() == expected["purple_points"]
    return r


def test_ridges_on_the_bezier_grid(cli, bezier_off, tmp_path):
    r = _same_ridges(cli, bezier_off, tmp_path)
    assert len(r.umbilic_index) > 0 and len(r.color) > 10


def test_ridges_with_options(cli, bezier_off, tmp_path):
    r = _same_ridges(cli, bezier_off, tmp_path, ("--tag", 4, "--filter", "strength", "--threshold", 0.5, "--rings", 3),
                     tag=4, filter="strength", threshold=0.5, rings=3)
    assert np.all(r.strength >= 0.5)


def test_ridges_on_fandisk(cli, fandisk_off, tmp_path):
    r = _same_ridges(cli, fandisk_off, tmp_path)
    assert len(r.color) > 0


def test_ridges_from_precomputed_curvature(bezier_off):
    V, F = jetridge.read_mesh(bezier_off)
    a = jetridge.ridges(V, F)
    b = jetridge.ridges(V, F, curvature=jetridge.curvature(V, F))
    assert np.array_equal(a.points, b.points) and np.array_equal(a.umbilic_positions, b.umbilic_positions)


def test_float32_is_its_float64_cast(bezier_off):
    V, F = jetridge.read_mesh(bezier_off)
    V32 = V.astype(np.float32)
    a = jetridge.curvature(V32, F.astype(np.int64))
    b = jetridge.curvature(V32.astype(np.float64), F)
    assert a.data.tobytes() == b.data.tobytes()
    fortran = jetridge.curvature(np.asfortranarray(V), F)
    assert fortran.data.tobytes() == jetridge.curvature(V, F).data.tobytes()
    ra = jetridge.ridges(V32, F)
    rb = jetridge.ridges(V32.astype(np.float64), F)
    assert np.array_equal(ra.points, rb.points) and np.array_equal(ra.umbilic_positions, rb.umbilic_positions)


def test_results_are_views_not_copies(bezier_off):
    V, F = jetridge.read_mesh(bezier_off)
    q = jetridge.curvature(V, F)
    assert q.k1.base is not None and np.shares_memory(q.k1, q.data) and np.shares_memory(q.normal, q.data)
    assert q.data.dtype.itemsize == 224 and q.normal.shape == (len(V), 3) and q.c.shape == (len(V), 5)


def test_derived_curvatures_on_a_sphere_like_grid(bezier_off):
    V, F = jetridge.read_mesh(bezier_off)
    q = jetridge.curvature(V, F)
    assert np.allclose(q.mean_curvature, (q.k1 + q.k2) / 2)
    assert np.allclose(q.gaussian_curvature, q.k1 * q.k2)
    s = q.shape_index
    assert np.all((s >= -1) & (s <= 1))
    # Where both curvatures are negative (a cap with this orientation) the index is below -1/2.
    cap = (q.k1 < 0) & (q.k2 < 0)
    assert np.all(s[cap] < -0.5) and np.all(q.curvedness >= np.abs(q.k2) / np.sqrt(2))


def _terms(text):
    """{(i, j): c} of a polynomial written 'c*u^i*v^j + ...' (a coefficient 1 may be left out)."""
    terms = {}
    for sign, body in re.findall(r"(^|[-+]) ?([^ ]+)", text.replace(" + ", " +").replace(" - ", " -")):
        c, i, j = 1, 0, 0
        for factor in body.split("*"):
            if factor.startswith("u"):
                i = int(factor[2:]) if factor.startswith("u^") else 1
            elif factor.startswith("v"):
                j = int(factor[2:]) if factor.startswith("v^") else 1
            else:
                c = int(factor)
        terms[(i, j)] = -c if sign == "-" else c
    return terms


def test_polysurf_P_Q_and_umbilics_of_bezier44(cli, tmp_path):
    surf = ROOT / "examples" / "bezier44.surf"
    cli("polysurf", "curve", surf, "-o", tmp_path / "P.txt")
    cli("polysurf", "turning", surf, "-o", tmp_path / "Q.txt")
    s = polysurf.read_surface(surf)
    assert s.kind == "bezier"
    c = polysurf.ridge_curve(s)
    assert c.P.text + "\n" == (tmp_path / "P.txt").read_text()
    Q = polysurf.turning_curve(c)
    assert Q.text + "\n" == (tmp_path / "Q.txt").read_text()
    for p in (c.P, Q):
        # The exact arrays are the text's polynomial, term by term.
        assert all(isinstance(x, int) for x in p.coefficients)
        assert _terms(p.text) == {(int(i), int(j)): x for (i, j), x in zip(p.exponents, p.coefficients)}
    assert c.P.terms == len(_terms(c.P.text)) > 1000 and Q.terms > c.P.terms
    cli("polysurf", "umbilics", surf, "--json", tmp_path / "u.json")
    expected = json.loads((tmp_path / "u.json").read_text())
    u = polysurf.umbilics(s)
    assert u.in_domain == len(u.boxes) == len(expected["umbilics"]) > 0
    for box, r, e in zip(u.boxes, u.ridges, expected["umbilics"]):
        assert [str(x) for x in box[:2]] == [str(x) for x in e["u_box_exact"]]
        assert [str(x) for x in box[2:]] == [str(x) for x in e["v_box_exact"]]
        assert r == (e["ridges"] or 0)
    assert (u.complex_solutions, u.real_solutions, u.in_domain) == (
        expected["complex"], expected["real"], expected["in_domain"])
    # The same document, by the library's one writer (timing aside).
    mine = json.loads(u.json())
    assert mine.pop("seconds") > 0 and expected.pop("seconds") > 0 and mine == expected


def test_polysurf_plot(cli, tmp_path):
    surf = ROOT / "examples" / "bezier44.surf"
    cli("polysurf", "plot", surf, "-n", 64, "-o", tmp_path / "plot.png", "--json", tmp_path / "plot.json")
    expected = json.loads((tmp_path / "plot.json").read_text())
    p = polysurf.plot(polysurf.read_surface(surf), resolution=64)
    assert [[int(i), int(j), polysurf.PIXEL_COLOURS[c]] for i, j, c in p.lit] == expected["lit"]
    assert len(p.lit) == expected["counts"]["lit"] > 64 and p.counts["roots"] == expected["roots"]
    lit = np.zeros((64, 64), bool)
    lit[p.lit[:, 1], p.lit[:, 0]] = True
    assert np.array_equal(lit, (p.flags & 1) == 1)


def test_polysurf_topology_counts_and_graph(cli, tmp_path):
    # A small generic height function (a few seconds): one 3-ridge umbilic, purple, critical and border points.
    surf = tmp_path / "small.surf"
    surf.write_text("domain -1 1 -1 1\nheight u^3 - 2*u*v^2 + (u^2 + 2*v^2)/2 + u*v/3 + v^3/5\n")
    cli("polysurf", "topology", surf, "--json", tmp_path / "G.json", "--svg", tmp_path / "G.svg", "--obj",
        tmp_path / "G.obj")
    g = json.loads((tmp_path / "G.json").read_text())
    t = polysurf.topology(surf)
    # The same files, by the library's one writer (timings aside).
    t.write_svg(tmp_path / "py.svg")
    t.write_obj(tmp_path / "py.obj")
    assert (tmp_path / "py.svg").read_bytes() == (tmp_path / "G.svg").read_bytes()
    assert (tmp_path / "py.obj").read_bytes() == (tmp_path / "G.obj").read_bytes()
    mine = json.loads(t.json())
    assert mine.pop("seconds").keys() == g.pop("seconds").keys() and mine == g
    for kind, n in t.counts.items():
        assert g["counts"][kind] == n
    assert t.counts["umbilic-3"] + t.counts["umbilic-1"] >= 1 and t.counts["border"] > 0
    assert g["counts"]["components"] == t.components and g["counts"]["edges"] == len(t.edges)
    assert [polysurf.VERTEX_KINDS[k] for k in t.kind] == [v["kind"] for v in g["vertices"]]
    assert [(Fraction(v["box"]["u_exact"][0]), Fraction(v["box"]["u_exact"][1]),
             Fraction(v["box"]["v_exact"][0]), Fraction(v["box"]["v_exact"][1])) for v in g["vertices"]] == t.boxes
    assert t.edges.tolist() == [[e["a"], e["b"]] for e in g["edges"]]
    assert [polysurf.EDGE_COLOURS[c] for c in t.edge_color] == [e["color"] for e in g["edges"]]
    for name, system in t.systems.items():
        e = g["systems"][name]
        assert (system["complex_solutions"], system["real_solutions"], system["in_domain"]) == (
            e["complex"], e["real"], e["in_domain"])
    assert t.degree_violations == g["degree_violations"] == []


def test_polysurf_topology_other_fibres(cli, tmp_path):
    # No pair of A - D, B, C is generic in u and the purple point at the origin has a branch
    # along its fibre v = 0: the library itself retries in the fibres u = const (a graph, not
    # a refusal), the same graph as the command line's, in the surface's own (u, v).
    surf = tmp_path / "second.surf"
    surf.write_text("domain -1 1 -1 1\nx u\ny v + 0.1*u^2\nz 0.5*u^2 + 0.3*v^2 + 0.2*u*v^2\n")
    cli("polysurf", "topology", surf, "--json", tmp_path / "G.json")
    g = json.loads((tmp_path / "G.json").read_text())
    t = polysurf.topology(surf)
    assert t.fibres == g["fibres"] == "u = const"
    assert "did not regularize" in t.fibres_choice and t.fibres_choice in g["fibres_choice"]
    assert (t.counts["umbilic-1"], t.counts["purple"], t.counts["critical"], t.counts["border"]) == (1, 1, 2, 6)
    assert len(t.edges) == 34 and t.components == 2 and t.degree_violations == []
    purple = [b for b, k in zip(t.boxes, t.kind) if polysurf.VERTEX_KINDS[k] == "purple"]
    assert len(purple) == 1 and purple[0][0] <= 0 <= purple[0][1] and purple[0][2] <= 0 <= purple[0][3]
    mine = json.loads(t.json())
    assert mine.pop("seconds").keys() == g.pop("seconds").keys() and mine == g
