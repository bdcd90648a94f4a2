"""Meshes from meshio and Open3D go straight in; ridge lines come back as an Open3D LineSet
and as a file meshio reads."""
import numpy as np
import pytest

import jetridge

meshio = pytest.importorskip("meshio")
o3d = pytest.importorskip("open3d")


def test_meshio_mesh_goes_straight_in(bezier_off, tmp_path):
    m = meshio.read(bezier_off)
    V, F = m.points, m.cells_dict["triangle"]
    q = jetridge.curvature(V, F)
    V0, F0 = jetridge.read_mesh(bezier_off)
    assert np.array_equal(V, V0) and np.array_equal(F, F0)
    assert q.data.tobytes() == jetridge.curvature(V0, F0).data.tobytes()
    r = jetridge.ridges(V, F)
    assert np.array_equal(r.points, jetridge.ridges(V0, F0).points)


def test_open3d_mesh_goes_straight_in(bezier_off):
    m = o3d.io.read_triangle_mesh(str(bezier_off))
    V, F = np.asarray(m.vertices), np.asarray(m.triangles)
    assert V.dtype == np.float64 and F.dtype == np.int32
    V0, F0 = jetridge.read_mesh(bezier_off)
    # Open3D reads OFF in single precision.
    assert np.array_equal(F, F0) and np.allclose(V, V0, rtol=0, atol=1e-6)
    q = jetridge.curvature(V, F)
    assert np.array_equal(q.k1, jetridge.curvature(np.array(V), np.array(F)).k1)
    r = jetridge.ridges(V, F)
    assert len(r.color) > 0


def test_point_cloud_from_open3d(bezier_off):
    V0, _ = jetridge.read_mesh(bezier_off)
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(V0))
    q = jetridge.curvature(np.asarray(pc.points), neighbors=30)
    assert np.array_equal(q.k1, jetridge.curvature(V0, neighbors=30).k1)


def test_ridge_lines_as_an_open3d_lineset(bezier_off):
    V, F = jetridge.read_mesh(bezier_off)
    r = jetridge.ridges(V, F)
    ls = r.to_open3d()
    assert isinstance(ls, o3d.geometry.LineSet)
    assert np.array_equal(np.asarray(ls.points), r.points)
    lines = np.asarray(ls.lines)
    assert len(lines) == len(r.segments) and np.array_equal(lines, r.segments)
    # Each segment joins two points of one line.
    start = r.offsets[r.segment_line]
    end = r.offsets[r.segment_line + 1]
    assert np.all((lines >= start[:, None]) & (lines < end[:, None]))
    colors = np.asarray(ls.colors)
    blue = r.segment_class == 0
    assert np.allclose(colors[blue], [0, 0, 1])


@pytest.mark.parametrize("ext", ["vtu", "vtk"])
def test_ridge_lines_as_a_meshio_file(bezier_off, tmp_path, ext):
    V, F = jetridge.read_mesh(bezier_off)
    r = jetridge.ridges(V, F)
    path = tmp_path / f"ridges.{ext}"
    meshio.write(path, r.to_meshio())
    back = meshio.read(path)
    assert np.allclose(back.points, r.points)
    assert np.array_equal(back.cells_dict["line"], r.segments)
    assert np.array_equal(back.cell_data_dict["class"]["line"], r.segment_class)
    assert np.allclose(back.cell_data_dict["strength"]["line"], r.strength[r.segment_line])
