"""docs/python.md: its Python code blocks run, in order, in one namespace, and make what they say."""
import re

import numpy as np
import pytest

from conftest import ROOT


def blocks():
    text = (ROOT / "docs" / "python.md").read_text()
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_the_tutorial_runs(tmp_path, monkeypatch, capsys):
    pytest.importorskip("matplotlib")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    code = blocks()
    assert len(code) >= 8
    namespace = {"__name__": "tutorial"}
    for i, block in enumerate(code):
        exec(compile(block, f"docs/python.md block {i + 1}", "exec"), namespace)
    out = capsys.readouterr().out
    assert "(14400, 3) float64 (28322, 3) int32" in out
    assert "k1 >= k2 everywhere: True" in out
    for name in ("bump.off", "bump-mean-curvature.png", "bump-ridges.png", "bump-ridges-jetridge.png",
                 "bump-ridges.vtk", "bump-ridges.json", "bump-ridges.vtu", "monkey-saddle-ridges.png"):
        assert (tmp_path / name).stat().st_size > 100, name
    r = namespace["r"]
    assert len(r.color) > 0 and namespace["image"].shape == (600, 800, 3)
    # The printed figures are the results'.
    assert f"{len(r.umbilic_index)} umbilics; {len(r.color)} ridge lines" in out
    u = namespace["u"]
    assert f"{u.complex_solutions} complex umbilics" in out and u.in_domain == len(u.boxes)
