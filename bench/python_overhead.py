"""Overhead of the Python package over the C++ pipeline: jetridge.curvature and
jetridge.ridges from Python against the jetridge command's own stage timings, on the Bézier
grid (60k vertices) and a 1M-vertex grid.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--reps 3] [--threads 2]

The C++ figures are the command's: `jetridge curvature` prints the fit's time (estimate_mesh,
adjacency included) and `jetridge ridges --report` the jets and ridge stages; the Python
figures time the calls on arrays already in memory, with the input checks and conversion
included, and the library's own time inside each call (Curvature.seconds, Ridges.timings_s):
their difference is what Python adds. Both run with the command's malloc tunables (huge pages, apps/huge_pages.hpp): this
script re-executes itself with them, as the command does.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CLI = ROOT / "build" / "bin" / "jetridge"
sys.path.insert(0, str(ROOT / "build" / "python"))


def tunables():
    text = (ROOT / "apps" / "huge_pages.hpp").read_text()
    m = re.search(r"kMallocTunables =\s*((?:\"[^\"]*\"\s*)+);", text)
    return "".join(re.findall(r"\"([^\"]*)\"", m.group(1)))


def cli(*args):
    return subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, check=True).stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--sizes", default="244,999", help="grid cells per side (245^2 = 60k, 1000^2 = 1M vertices)")
    a = ap.parse_args()
    import numpy as np
    import jetridge

    print(f"jetridge {jetridge.__version__}, threads {a.threads or os.cpu_count()}, best of {a.reps}")
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("| mesh | vertices | call | C++ command (s) | library inside the Python call (s) | Python call (s) "
          "| overhead (s) | overhead / library |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for n in map(int, a.sizes.split(",")):
            mesh = Path(tmp) / f"bezier{n}.off"
            cli("generate", "bezier", "-n", n, "-o", mesh)
            V, F = jetridge.read_mesh(mesh)
            # C++: the command's own timings of the same stages.
            fit = []
            for _ in range(a.reps):
                out = cli("curvature", mesh, "-o", Path(tmp) / "q.csv", "--threads", a.threads)
                fit.append(float(re.search(r"fit ([0-9.]+)s", out).group(1)))
            jets, ridges = [], []
            for _ in range(a.reps):
                cli("ridges", mesh, "--report", Path(tmp) / "r.json", "-q", "--threads", a.threads)
                t = json.loads((Path(tmp) / "r.json").read_text())["timings_s"]
                stages = {k: v for k, v in t.items() if k not in ("read", "total", "write", "render")}
                jets.append(stages["jets"])
                ridges.append(sum(stages.values()))
            # Python: the calls on arrays in memory, and the library's own time inside each call.
            py_fit, py_ridges, checks = [], [], []
            for _ in range(a.reps):
                t0 = time.perf_counter()
                jetridge._jetridge._check_mesh(V, F, False)
                checks.append(time.perf_counter() - t0)
                t0 = time.perf_counter()
                q = jetridge.curvature(V, F, threads=a.threads)
                py_fit.append((time.perf_counter() - t0, q.seconds))
                del q
                t0 = time.perf_counter()
                r = jetridge.ridges(V, F, threads=a.threads)
                py_ridges.append((time.perf_counter() - t0, sum(r.timings_s.values())))
                del r
            name = f"Bézier grid {n + 1}x{n + 1}"
            for stage, c, p in (("curvature", min(fit), py_fit), ("ridges", min(ridges), py_ridges)):
                total = min(t for t, _ in p)
                inner = min(i for _, i in p)
                over = min(t - i for t, i in p)
                print(f"| {name} | {len(V)} | {stage} | {c:.3f} | {inner:.3f} | {total:.3f} | {over:.4f} "
                      f"| {over / inner:.2%} |")
            print(f"| {name} | {len(V)} | of which the input checks (finite, indices, manifold) | | | | "
                  f"{min(checks):.4f} | |")
            del V, F


if __name__ == "__main__":
    if os.environ.get("JETRIDGE_HUGE_PAGES") is None and "glibc.malloc." not in os.environ.get("GLIBC_TUNABLES", ""):
        env = dict(os.environ, JETRIDGE_HUGE_PAGES="1", GLIBC_TUNABLES=tunables())
        os.execve(sys.executable, [sys.executable, *sys.argv], env)
    main()
