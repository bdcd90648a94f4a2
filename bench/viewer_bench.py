#!/usr/bin/python3
"""The viewer on a large mesh: the Bezier grid with N x N cells (default 999: 1M vertices) and its
ridges; the HTML file's size and the time from opening the page to its first frame in headless
Chromium (SwiftShader, software WebGL), median of --runs loads, with the browser's CPU time.

  /usr/bin/python3 bench/viewer_bench.py --cli build/bin/jetridge [--cli OTHER/jetridge ...] [--also-args ...] [--cells 999] [--runs 3] [--work DIR]

On a shared machine, `chrt -f 50` before it gives the browser the cores as on an idle machine.

With several --cli, each writes its page from the same mesh and ridges, and the pages are loaded
in turn (A, B, A, B, ...), so that they share the machine's load; the first is the reference of
the ratios.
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

TICK = os.sysconf("SC_CLK_TCK")


def timed(cmd):
    t = time.time()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.time() - t


def browser_cpu(root):
    """CPU seconds (user + system) of the process tree under `root` (chromedriver: the browser,
    its renderer and GPU processes), children that ended and were waited for included."""
    children, stat = {}, {}
    for p in os.listdir("/proc"):
        if not p.isdigit():
            continue
        try:
            with open(f"/proc/{p}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        pid, ppid = int(p), int(fields[1])
        children.setdefault(ppid, []).append(pid)
        stat[pid] = sum(int(x) for x in fields[11:15])  # utime stime cutime cstime
    total, todo = 0, [root]
    while todo:
        pid = todo.pop()
        total += stat.get(pid, 0)
        todo.extend(children.get(pid, []))
    return total / TICK


def metrics(driver):
    return {m["name"]: m["value"] for m in driver.execute_cdp_cmd("Performance.getMetrics", {})["metrics"]}


def load(driver, page):
    driver.get("about:blank")
    root = driver.service.process.pid
    m0 = metrics(driver)
    c0, t = browser_cpu(root), time.time()
    driver.get("file://" + os.path.abspath(page))
    # Poll for the first frame (the deferred arrays are read after it), then for ready.
    while not driver.execute_script("return window.jetridge && window.jetridge.firstFrameMs"):
        time.sleep(0.05)
    c1 = browser_cpu(root)
    test_viewer.wait_ready(driver, timeout=300)
    wall = time.time() - t
    c2 = browser_cpu(root)
    r = driver.execute_script("return [window.jetridge.firstFrameMs, window.jetridge.timings, "
                              "performance.getEntriesByType('navigation')[0].loadEventEnd, window.jetridge.fullFrameMs]")
    m1 = metrics(driver)
    return {"frame": r[0] / 1000, "stages": r[1], "wall": wall, "cpu_frame": c1 - c0, "cpu_ready": c2 - c0,
            "loaded": r[2] / 1000, "main_cpu": m1["TaskDuration"] - m0["TaskDuration"], "full": (r[3] or r[0]) / 1000,
            "orbit": orbit(driver)}


def orbit(driver, seconds=3.0, steps=30):
    """Frames drawn per second while the view is dragged (orbit) for `seconds`."""
    from selenium.webdriver.common.action_chains import ActionChains
    canvas = driver.find_element("id", "jr-canvas")
    f0 = driver.execute_script("return window.jetridge.frames")
    chain = ActionChains(driver, duration=0).move_to_element(canvas).click_and_hold()
    for i in range(steps):
        chain.move_by_offset(8 if i % 2 == 0 else -4, 2).pause(seconds / steps)
    t = time.time()
    chain.perform()
    f1 = driver.execute_script("return [window.jetridge.frames, window.jetridge.drawn]")
    dt = time.time() - t
    ActionChains(driver, duration=0).release().perform()
    if f0 is None:  # a page that does not count its frames
        return {"fps": float("nan"), "drawn": "?"}
    return {"fps": (f1[0] - f0) / dt, "drawn": f1[1]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", action="append", required=True)
    ap.add_argument("--cells", type=int, default=999)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--work")
    ap.add_argument("--view-args", nargs="*", default=[], help="more options of jetridge view, e.g. --no-deflate")
    ap.add_argument("--also-args", nargs="*", default=None,
                    help="a second page from the first --cli with these options more, e.g. --coarse-above 0")
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="jetridge-viewer-bench-")
    os.makedirs(work, exist_ok=True)
    mesh, report = (os.path.join(work, f) for f in ("bezier.off", "bezier.json"))
    cli = a.cli[0]
    # A --work that already holds the mesh and its ridges (of --cells) reuses them.
    t_ridges = 0.0
    if not (a.work and os.path.exists(mesh) and os.path.exists(report)):
        subprocess.run([cli, "generate", "bezier", "-n", str(a.cells), "-o", mesh], check=True, stdout=subprocess.DEVNULL)
        t_ridges = timed([cli, "ridges", mesh, "--report", report, "-q"])
    pages, t_view = [], []
    runs = [(c, a.view_args) for c in a.cli]
    if a.also_args is not None:
        runs.append((cli, a.view_args + a.also_args))
    for i, (c, args) in enumerate(runs):
        pages.append(os.path.join(work, f"bezier-{i}.html"))
        t_view.append(timed([c, "view", mesh, "--ridges", report, "-o", pages[-1], "-q", *args]))
    driver, profile = test_viewer.browser()
    # Main-thread CPU time of the page (TaskDuration in thread ticks: what the load does not inflate).
    driver.execute_cdp_cmd("Performance.enable", {"timeDomain": "threadTicks"})
    results = [[] for _ in pages]
    try:
        for _ in range(a.runs):
            for i, page in enumerate(pages):
                results[i].append(load(driver, page))
        agent = driver.execute_script("return navigator.userAgent")
    finally:
        driver.quit()
    for rs in results:
        for r in rs:
            r["orbit_fps"] = r["orbit"]["fps"]
    vertices = (a.cells + 1) ** 2
    med = lambda rs, k: statistics.median(r[k] for r in rs)
    print(f"mesh          Bezier grid {a.cells}x{a.cells} cells: {vertices} vertices, {2 * a.cells * a.cells} triangles")
    print(f"ridges        {t_ridges:.1f} s (jetridge ridges --report)")
    for i, ((c, args), page, rs) in enumerate(zip(runs, pages, results)):
        print(f"[{i}] {c} view {' '.join(args)}")
        print(f"  view        {t_view[i]:.1f} s (jetridge view: reading, jets, writing)")
        print(f"  html        {os.path.getsize(page) / 1e6:.1f} MB")
        print(f"  full mesh   {med(rs, 'full'):.2f} s median to the frame with every triangle ({', '.join('%.2f' % r['full'] for r in rs)})")
        print(f"  orbit       {med(rs, 'orbit_fps'):.1f} frames per second while dragging (the {rs[0]['orbit']['drawn']} mesh drawn)")
        print(f"  first frame {med(rs, 'frame'):.2f} s median of {a.runs} ({', '.join('%.2f' % r['frame'] for r in rs)}); "
              f"browser CPU {med(rs, 'cpu_frame'):.2f} s to it, {med(rs, 'cpu_ready'):.2f} s to ready")
        st = sorted(rs, key=lambda r: r["frame"])[a.runs // 2]["stages"]
        parts = [f"script starts {st['start'] / 1000:.2f} s (HTML parsed)",
                 f"arrays decoded {(st['decoded'] - st['start']) / 1000:.2f} s (base64 {st.get('base64', 0) / 1000:.2f} s"
                 + (f", inflate {st['inflate'] / 1000:.2f} s, filters {st['filters'] / 1000:.2f} s" if 'inflate' in st else "") + ")",
                 f"scene built {(st['built'] - st['decoded']) / 1000:.2f} s", f"drawn {(st['rendered'] - st['built']) / 1000:.2f} s"]
        print("    of which  " + ", ".join(parts))
        print(f"  main thread {med(rs, 'main_cpu'):.2f} s CPU (page's tasks, thread ticks); load event ends at {med(rs, 'loaded'):.2f} s")
        print(f"  wall        {med(rs, 'wall'):.2f} s median from driver.get to the page reporting ready")
        if i > 0:
            r0 = results[0]
            print(f"  vs [0]      first frame x{med(rs, 'frame') / med(r0, 'frame'):.2f}, browser CPU to first frame "
                  f"x{med(rs, 'cpu_frame') / med(r0, 'cpu_frame'):.2f}, file x{os.path.getsize(page) / os.path.getsize(pages[0]):.2f}")
    print(f"browser       {agent}")
    print(f"load average  {os.getloadavg()[0]:.1f} ({os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
