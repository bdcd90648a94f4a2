#!/usr/bin/python3
"""The viewer on a large mesh: the Bezier grid with N x N cells (default 999: 1M vertices) and its
ridges; the HTML file's size and the time from opening the page to its first frame in headless
Chromium (SwiftShader, software WebGL), median of --runs loads.

  /usr/bin/python3 bench/viewer_bench.py --cli build/bin/jetridge [--cells 999] [--runs 3] [--work DIR]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "viewer"))
import test_viewer  # noqa: E402  (the browser set-up of the test)


def timed(cmd):
    t = time.time()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.time() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--cells", type=int, default=999)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--work")
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="jetridge-viewer-bench-")
    os.makedirs(work, exist_ok=True)
    mesh, report, page = (os.path.join(work, f) for f in ("bezier.off", "bezier.json", "bezier.html"))
    subprocess.run([a.cli, "generate", "bezier", "-n", str(a.cells), "-o", mesh], check=True, stdout=subprocess.DEVNULL)
    t_ridges = timed([a.cli, "ridges", mesh, "--report", report, "-q"])
    t_view = timed([a.cli, "view", mesh, "--ridges", report, "-o", page, "-q"])
    size = os.path.getsize(page)
    driver, profile = test_viewer.browser()
    frames = []
    try:
        for _ in range(a.runs):
            driver.get("about:blank")
            driver.get("file://" + os.path.abspath(page))
            test_viewer.wait_ready(driver, timeout=300)
            frames.append(driver.execute_script("return window.jetridge.firstFrameMs") / 1000)
        info = driver.execute_script("return [window.jetridge.visibleSegments, navigator.userAgent]")
    finally:
        driver.quit()
    vertices = (a.cells + 1) ** 2
    print(f"mesh          Bezier grid {a.cells}x{a.cells} cells: {vertices} vertices, {2 * a.cells * a.cells} triangles")
    print(f"ridges        {t_ridges:.1f} s (jetridge ridges --report), {info[0]} ridge segments in the page")
    print(f"view          {t_view:.1f} s (jetridge view: reading, jets, writing)")
    print(f"html          {size / 1e6:.1f} MB")
    print(f"first frame   {statistics.median(frames):.2f} s median of {a.runs} ({', '.join('%.2f' % f for f in frames)})")
    print(f"browser       {info[1]}")


if __name__ == "__main__":
    main()
