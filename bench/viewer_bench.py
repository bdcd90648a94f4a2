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
    ap.add_argument("--view-args", nargs="*", default=[], help="more options of jetridge view, e.g. --no-deflate")
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="jetridge-viewer-bench-")
    os.makedirs(work, exist_ok=True)
    mesh, report, page = (os.path.join(work, f) for f in ("bezier.off", "bezier.json", "bezier.html"))
    subprocess.run([a.cli, "generate", "bezier", "-n", str(a.cells), "-o", mesh], check=True, stdout=subprocess.DEVNULL)
    t_ridges = timed([a.cli, "ridges", mesh, "--report", report, "-q"])
    t_view = timed([a.cli, "view", mesh, "--ridges", report, "-o", page, "-q", *a.view_args])
    size = os.path.getsize(page)
    driver, profile = test_viewer.browser()
    frames, walls, stages = [], [], []
    try:
        for _ in range(a.runs):
            driver.get("about:blank")
            t = time.time()
            driver.get("file://" + os.path.abspath(page))
            test_viewer.wait_ready(driver, timeout=300)
            walls.append(time.time() - t)
            frames.append(driver.execute_script("return window.jetridge.firstFrameMs") / 1000)
            stages.append(driver.execute_script("return window.jetridge.timings"))
        info = driver.execute_script("return [window.jetridge.visibleSegments, navigator.userAgent]")
    finally:
        driver.quit()
    vertices = (a.cells + 1) ** 2
    print(f"mesh          Bezier grid {a.cells}x{a.cells} cells: {vertices} vertices, {2 * a.cells * a.cells} triangles")
    print(f"ridges        {t_ridges:.1f} s (jetridge ridges --report), {info[0]} ridge segments in the page")
    print(f"view          {t_view:.1f} s (jetridge view: reading, jets, writing)")
    print(f"html          {size / 1e6:.1f} MB")
    print(f"first frame   {statistics.median(frames):.2f} s median of {a.runs} ({', '.join('%.2f' % f for f in frames)})")
    m = sorted(range(a.runs), key=lambda i: frames[i])[a.runs // 2]
    st = stages[m]
    print(f"  of which     script starts {st['start'] / 1000:.2f} s (HTML parsed), arrays decoded {(st['decoded'] - st['start']) / 1000:.2f} s "
          f"(base64 {st['base64'] / 1000:.2f} s), scene built {(st['built'] - st['decoded']) / 1000:.2f} s, "
          f"drawn {(st['rendered'] - st['built']) / 1000:.2f} s")
    print(f"wall          {statistics.median(walls):.2f} s median from driver.get to the page reporting ready")
    print(f"browser       {info[1]}")
    print(f"load average  {os.getloadavg()[0]:.1f} ({os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
