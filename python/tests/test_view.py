"""jetridge.view and jetridge.polysurf.view write the page of `jetridge view`, byte for byte."""
import pytest

import jetridge
from jetridge import polysurf

CUBIC = "domain -1 1 -1 1\nheight u^3 + 2*u*v^2 - v^3 + u^2*v + u*v\n"


def test_mesh_page_is_the_clis(cli, bezier_off, tmp_path):
    report, quantities, page = tmp_path / "r.json", tmp_path / "q.csv", tmp_path / "cli.html"
    cli("ridges", bezier_off, "--report", report, "-q")
    cli("curvature", bezier_off, "-o", quantities, "-q")
    cli("view", bezier_off, "--ridges", report, "--curvature", quantities, "--up", "-y", "-o", page, "-q")
    V, F = jetridge.read_mesh(bezier_off)
    c = jetridge.curvature(V, F)
    r = jetridge.ridges(V, F, curvature=c)
    mine = tmp_path / "py.html"
    jetridge.view(mine, V, F, curvature=c, ridges=r, up="-y", title=bezier_off.name)
    assert mine.read_bytes() == page.read_bytes()
    # The default quantities are curvature()'s: the same page.
    again = tmp_path / "py2.html"
    jetridge.view(again, V, F, ridges=r, up="-y", title=bezier_off.name)
    assert again.read_bytes() == page.read_bytes()
    # Without quantities the page is smaller and has none.
    bare = tmp_path / "bare.html"
    jetridge.view(bare, V, F, curvature=False)
    assert b'"quantities"' not in bare.read_bytes() and bare.stat().st_size < page.stat().st_size


def test_coarse_copy_is_the_clis(cli, bezier_off, tmp_path):
    page, mine = tmp_path / "cli.html", tmp_path / "py.html"
    cli("view", bezier_off, "--no-jets", "--coarse-above", "100", "-o", page, "-q")
    V, F = jetridge.read_mesh(bezier_off)
    jetridge.view(mine, V, F, curvature=False, title=bezier_off.name, coarse_above=100)
    assert mine.read_bytes() == page.read_bytes()
    assert b'"coarse_indices"' in page.read_bytes()
    with pytest.raises(ValueError, match="coarse_above"):
        jetridge.view(mine, V, F, curvature=False, coarse_above=-1)


def test_surface_page_with_its_graph_is_the_clis(cli, tmp_path):
    surf, graph, page = tmp_path / "cubic.surf", tmp_path / "g.json", tmp_path / "cli.html"
    surf.write_text(CUBIC)
    cli("polysurf", "topology", surf, "--json", graph)
    cli("view", surf, "--topology", graph, "--grid", "40", "-o", page, "-q")
    s = polysurf.read_surface(surf)
    t = polysurf.topology(s)
    mine = tmp_path / "py.html"
    polysurf.view(s, mine, topology=t, grid=40, title=surf.name)
    assert mine.read_bytes() == page.read_bytes()
    assert b'"graph"' in page.read_bytes()


def test_bad_arguments(bezier_off, tmp_path):
    V, F = jetridge.read_mesh(bezier_off)
    with pytest.raises(ValueError, match="html"):
        jetridge.view(tmp_path / "x.png", V, F, curvature=False)
    with pytest.raises(ValueError, match="up"):
        jetridge.view(tmp_path / "x.html", V, F, curvature=False, up="w")
    with pytest.raises(TypeError, match="Curvature"):
        jetridge.view(tmp_path / "x.html", V, F, curvature=V)
    small_V, small_F = V[:4], [[0, 1, 2], [0, 2, 3]]
    r = jetridge.ridges(V, F)
    with pytest.raises(ValueError, match="another mesh"):
        jetridge.view(tmp_path / "x.html", small_V, small_F, curvature=False, ridges=r)
    s = polysurf.parse_surface(CUBIC)
    with pytest.raises(ValueError, match="grid"):
        polysurf.view(s, tmp_path / "x.html", grid=1)
    with pytest.raises(TypeError, match="Topology"):
        polysurf.view(s, tmp_path / "x.html", topology="g.json")
    assert not list(tmp_path.glob("x.*"))
