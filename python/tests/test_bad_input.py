"""Every bad input raises a clear exception; none crashes the interpreter."""
import numpy as np
import pytest

import jetridge
from jetridge import polysurf


@pytest.fixture(scope="module")
def mesh():
    # A 6 x 6 grid of a paraboloid: 36 vertices, 50 triangles.
    n = 6
    x, y = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n))
    V = np.column_stack([x.ravel(), y.ravel(), (x * x + 0.5 * y * y).ravel()])
    F = []
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            F += [[a, a + 1, a + n + 1], [a, a + n + 1, a + n]]
    return V, np.array(F, dtype=np.int32)


BAD_V = [
    (lambda V: V[:, :2], ValueError, r"V must have shape \(n, 3\), got \(36, 2\)"),
    (lambda V: V.ravel(), ValueError, r"V must have shape \(n, 3\), got \(108,\)"),
    (lambda V: V[None], ValueError, "shape"),
    (lambda V: V.astype(np.int64), TypeError, "float64 or float32, got int64"),
    (lambda V: V.astype(np.complex128), TypeError, "float64 or float32"),
    (lambda V: V.astype(np.float16), TypeError, "float64 or float32, got float16"),
    (lambda V: V.astype(object), TypeError, "float64 or float32, got object"),
    (lambda V: np.zeros((0, 3)), ValueError, "V is empty"),
    (lambda V: np.where(np.arange(36)[:, None] == 7, np.nan, V), ValueError, r"vertex 7 has a non-finite coordinate \(nan\)"),
    (lambda V: np.where(np.arange(36)[:, None] == 3, np.inf, V), ValueError, r"vertex 3 has a non-finite coordinate \(inf\)"),
    (lambda V: np.repeat(V, 2, axis=0)[::2], ValueError, "strided view"),
    (lambda V: None, TypeError, "V is None"),
    (lambda V: "mesh.off", TypeError, "float64 or float32"),
]


@pytest.mark.parametrize("make,error,message", BAD_V)
def test_bad_positions(mesh, make, error, message):
    V, F = mesh
    bad = make(V)
    with pytest.raises(error, match=message):
        jetridge.curvature(bad, F)
    with pytest.raises(error, match=message):
        jetridge.ridges(bad, F)


BAD_F = [
    (lambda F: F[:, :2], ValueError, r"F must have shape \(m, 3\)"),
    (lambda F: F.astype(np.float64), TypeError, "integer array"),
    (lambda F: F.astype(bool), TypeError, "integer array"),
    (lambda F: np.zeros((0, 3), np.int32), ValueError, "F is empty"),
    (lambda F: np.where(F == 35, 36, F), ValueError, r"refers to vertex 36, out of range \(V has 36 vertices, indices 0..35\)"),
    (lambda F: np.where(F == 0, -1, F), ValueError, "refers to vertex -1, out of range"),
    (lambda F: np.where(F == 0, 2**40, F.astype(np.int64)), ValueError, "refers to vertex 1099511627776, out of range"),
    (lambda F: np.where(F == 0, 2**64 - 1, F.astype(np.uint64)), ValueError, "refers to vertex 18446744073709551615"),
    (lambda F: np.repeat(F, 2, axis=0)[::2], ValueError, "strided view"),
    (lambda F: F[:-2], ValueError, r"isolated vertex\(es\)"),
    (lambda F: np.vstack([F, F[:1]]), ValueError, r"non-manifold edge\(s\)"),
]


@pytest.mark.parametrize("make,error,message", BAD_F)
def test_bad_faces(mesh, make, error, message):
    V, F = mesh
    bad = make(F)
    with pytest.raises(error, match=message):
        jetridge.curvature(V, bad)
    with pytest.raises(error, match=message):
        jetridge.ridges(V, bad)


def test_lenient_accepts_what_it_says(mesh):
    V, F = mesh
    q = jetridge.curvature(V, F[:-2], lenient=True)
    assert q.flags[35] & jetridge.FLAGS["isolated"] and np.isnan(q.k1[35])


BAD_OPTIONS = [
    (dict(degree=10), ValueError, "degree 10: must be 1..9"),
    (dict(degree=0), ValueError, "degree 0: must be 1..9"),
    (dict(degree=10**30), ValueError, "must be 1..9"),
    (dict(degree=-(2**70)), ValueError, "must be 1..9"),
    (dict(degree=2.5), TypeError, "degree must be an integer"),
    (dict(degree="4"), TypeError, "degree must be an integer"),
    (dict(degree=True), TypeError, "degree must be an integer"),
    (dict(degree=3, monge_degree=4), ValueError, "monge_degree 4 exceeds degree 3"),
    (dict(fit="lsq"), ValueError, "fit 'lsq'"),
    (dict(frame="z"), ValueError, "frame 'z'"),
    (dict(rings=0), ValueError, "rings 0"),
    (dict(rings=2, neighbors=20), ValueError, "exclude each other"),
    (dict(neighbors=2), ValueError, "neighbors 2"),
    # as the CLI: interpolation fits exactly N_n points, which another rule would cut in ring order
    (dict(fit="interp", rings=2), ValueError,
     r"^fit='interp' uses exactly N_n = 15 points \(degree 4\), not rings=2: use fit='approx', rings=2, "
     r"or fit='interp' alone$"),
    (dict(fit="interp", degree=3, rings=1), ValueError, r"exactly N_n = 10 points \(degree 3\), not rings=1"),
    (dict(fit="interp", neighbors=20), ValueError,
     r"^fit='interp' uses exactly N_n = 15 points \(degree 4\), not neighbors=20: use fit='approx', neighbors=20, "
     r"or fit='interp' alone$"),
    (dict(threads=-1), ValueError, "threads -1"),
    (dict(max_condition=float("nan")), ValueError, "max_condition"),
    (dict(progress=3), TypeError, "progress must be"),
]


@pytest.mark.parametrize("options,error,message", BAD_OPTIONS)
def test_bad_options(mesh, options, error, message):
    V, F = mesh
    with pytest.raises(error, match=message):
        jetridge.curvature(V, F, **options)
    with pytest.raises(error, match=message):
        jetridge.ridges(V, F, **options)


BAD_RIDGE_OPTIONS = [
    (dict(degree=2), ValueError, "third-order Monge coefficients"),
    (dict(monge_degree=2), ValueError, "third-order Monge coefficients"),
    (dict(tag=5), ValueError, "tag 5"),
    (dict(tag=4, degree=3), ValueError, "tag 4 needs P1, P2"),
    (dict(filter="sharp"), ValueError, "filter 'sharp'"),
    (dict(filter="strength"), ValueError, "needs a threshold"),
    (dict(threshold=1.0), ValueError, "threshold needs filter"),
    (dict(filter="strength", threshold=-1), ValueError, "threshold -1: must be at least 0"),
    (dict(filter="sharpness", threshold=1, degree=3), ValueError, "needs P1, P2"),
    (dict(umbilic_patch=0.1), ValueError, "umbilic_patch 0.1"),
    (dict(curvature=np.zeros(36)), TypeError, "jetridge.Curvature"),
]


@pytest.mark.parametrize("options,error,message", BAD_RIDGE_OPTIONS)
def test_bad_ridge_options(mesh, options, error, message):
    V, F = mesh
    with pytest.raises(error, match=message):
        jetridge.ridges(V, F, **options)


def test_interpolation_with_its_own_number_of_points(mesh):
    V, F = mesh
    alone = jetridge.curvature(V, F, fit="interp", threads=1)
    given = jetridge.curvature(V, F, fit="interp", neighbors=15, threads=1)  # N_n itself: the same fit
    assert np.isfinite(alone.k1).sum() == 36
    np.testing.assert_array_equal(alone.k1, given.k1)


def test_curvature_of_another_mesh(mesh):
    V, F = mesh
    q = jetridge.curvature(V[:30], lenient=True)  # a cloud of 30 points
    with pytest.raises(ValueError, match="curvature has 30 vertices, V 36"):
        jetridge.ridges(V, F, curvature=q)


def test_point_cloud_options(mesh):
    V, F = mesh
    with pytest.raises(ValueError, match="rings needs a mesh"):
        jetridge.curvature(V, rings=2)
    with pytest.raises(ValueError, match="N has 35 rows, V 36"):
        jetridge.curvature(V, normals=V[:35])
    with pytest.raises(ValueError, match="normals"):
        jetridge.curvature(V, F, normals=V)


def test_bad_files(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such file"):
        jetridge.read_mesh(tmp_path / "missing.off")
    (tmp_path / "bad.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 nan\n3 0 1 2\n")
    with pytest.raises(ValueError, match="bad.off"):
        jetridge.read_mesh(tmp_path / "bad.off")
    (tmp_path / "mesh.xyz").write_text("0 0 0\n1 0 0\n0 1 0\n")
    with pytest.raises(ValueError, match="point cloud"):
        jetridge.read_mesh(tmp_path / "mesh.xyz")
    (tmp_path / "a.foo").write_text("x")
    with pytest.raises(ValueError, match="a.foo"):
        jetridge.read_points(tmp_path / "a.foo")
    with pytest.raises(TypeError, match="path must be"):
        jetridge.read_mesh(3)


def test_bad_outputs(mesh, tmp_path):
    V, F = mesh
    q = jetridge.curvature(V, F)
    with pytest.raises(ValueError, match="must end in .csv or .ply"):
        jetridge.write_curvature(tmp_path / "q.txt", V, q)
    with pytest.raises(ValueError, match="V has 30 rows but the curvature result 36"):
        jetridge.write_curvature(tmp_path / "q.csv", V[:30], q)
    with pytest.raises(TypeError, match="jetridge.Curvature"):
        jetridge.write_curvature(tmp_path / "q.csv", V, q.data)
    r = jetridge.ridges(V, F)
    with pytest.raises(ValueError, match="r.txt"):
        r.write(tmp_path / "r.txt")
    with pytest.raises(Exception, match="nodir"):
        r.write(tmp_path / "nodir" / "r.vtk")
    with pytest.raises(ValueError, match="size"):
        r.render(width=16000, height=16000)
    with pytest.raises(ValueError, match="elevation"):
        r.render(view=(0, 100))


def test_bad_surfaces(tmp_path):
    with pytest.raises(ValueError, match=r"<string>:2:\d+"):
        polysurf.parse_surface("domain 0 1 0 1\nheight u^2 + * v\n")
    with pytest.raises(ValueError, match="degree"):
        polysurf.parse_surface("domain 0 1 0 1\nheight u^200\n")
    with pytest.raises(TypeError):
        polysurf.parse_surface(b"height u")
    with pytest.raises(FileNotFoundError):
        polysurf.read_surface(tmp_path / "none.surf")
    s = polysurf.parse_surface("domain -1 1 -1 1\nheight u^3 - 3*u*v^2 + (u^2 + v^2)/2\n")
    with pytest.raises(ValueError, match="width"):
        polysurf.umbilics(s, width=0)
    with pytest.raises(ValueError, match="check"):
        polysurf.ridge_curve(s, check="maybe")
    with pytest.raises(ValueError, match="time_limit"):
        polysurf.ridge_curve(s, time_limit=-1)
    with pytest.raises(ValueError, match="resolution"):
        polysurf.plot(s, resolution=10**6)
    # A plane: no curvature anywhere, P vanishes identically.
    with pytest.raises(ValueError):
        polysurf.ridge_curve(polysurf.parse_surface("domain 0 1 0 1\nheight u + v\n"))
