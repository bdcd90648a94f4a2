#!/usr/bin/python3
"""The HTML viewer in a real browser (headless Chromium through Selenium and chromedriver).

For the Bezier grid and for CGAL's fandisk, `jetridge view` writes a page that must load with no
console error; its screenshot has ridge-coloured pixels and colour-map pixels; turning a ridge
class off and moving the strength slider change the pixel counts; clicking a known vertex shows
its values (those of the CSV given to the page). For a polynomial surface with its certified ridge
graph (`polysurf topology`), the page shows the graph's edges and vertices as the JSON has them,
hiding the graph removes its pixels, and the domain view draws it over (u, v): u to the right and
v upward on the screen.

  /usr/bin/python3 tests/viewer/test_viewer.py --cli build/bin/jetridge [--keep DIR] [--figure PNG]
Exits 77 (skipped) when Chromium, chromedriver or Selenium are missing.
"""
import argparse
import csv
import io
import json
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
import time

SKIP = 77


def browser():
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        print("skipped: python3-selenium is not installed")
        sys.exit(SKIP)
    chromium = shutil.which("chromium")
    driver = shutil.which("chromedriver")
    if not chromium or not driver:
        print("skipped: chromium or chromium-driver is not installed")
        sys.exit(SKIP)
    profile = tempfile.mkdtemp(prefix="jetridge-chromium-")
    opts = webdriver.ChromeOptions()
    opts.binary_location = chromium
    for a in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
              "--disable-background-networking", "--disable-component-update", "--disable-sync",
              "--disable-dev-shm-usage", "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
              "--window-size=1000,700", "--user-data-dir=" + profile]:
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    d = webdriver.Chrome(service=Service(driver), options=opts)
    d.set_window_size(1000, 700)
    d.set_script_timeout(300)
    return d, profile


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        raise SystemExit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")
    return r.stdout


def page_for(cli, mesh, work, name, ridge_args=()):
    report = os.path.join(work, name + ".json")
    quantities = os.path.join(work, name + ".csv")
    page = os.path.join(work, name + ".html")
    run([cli, "ridges", mesh, "--report", report, "-q", *ridge_args])
    run([cli, "curvature", mesh, "-o", quantities, "-q"])
    run([cli, "view", mesh, "--ridges", report, "--curvature", quantities, "-o", page, "-q"])
    with open(quantities) as f:
        rows = list(csv.DictReader(f))
    return page, rows


SHOTS = []
FIGURE = FIGURE_GRAPH = None


def pixels(driver):
    from PIL import Image
    img = Image.open(io.BytesIO(driver.get_screenshot_as_png())).convert("RGB")
    SHOTS.append(img)
    # Only the picture: right of the panel (whose swatches have the ridge colours too).
    left = int(driver.execute_script("return document.getElementById('jr-panel').getBoundingClientRect().right")) + 2
    return img, list(img.crop((left, 0, img.width, img.height)).getdata())


RIDGE = [(30, 70, 255), (0, 190, 40), (235, 20, 20), (255, 215, 0)]


def ridge_counts(data):
    counts = [0, 0, 0, 0]
    for p in data:
        for k, c in enumerate(RIDGE):
            if abs(p[0] - c[0]) + abs(p[1] - c[1]) + abs(p[2] - c[2]) < 40:
                counts[k] += 1
                break
    return counts


def saturated(data):
    """Pixels of the colour map: clearly coloured, and not a ridge colour."""
    n = 0
    for p in data:
        if max(p) - min(p) > 45 and all(abs(p[0] - c[0]) + abs(p[1] - c[1]) + abs(p[2] - c[2]) >= 60 for c in RIDGE):
            n += 1
    return n


def wait_ready(driver, timeout=120):
    t0 = time.time()
    while time.time() - t0 < timeout:
        state = driver.execute_script("return window.jetridge && {ready: window.jetridge.ready, errors: window.jetridge.errors}")
        if state and state["errors"]:
            raise AssertionError("page errors: " + "; ".join(state["errors"]))
        if state and state["ready"]:
            return
        time.sleep(0.1)
    raise AssertionError("the page was not ready in %d s" % timeout)


def settle(driver):
    # Two animation frames: the render requested by the last change is on the screen.
    driver.execute_async_script("const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(done));")


def check(cond, what):
    if not cond:
        raise AssertionError(what)
    print("  ok:", what)


def exercise(driver, page, rows, name):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    print(name)
    driver.get("file://" + os.path.abspath(page))
    wait_ready(driver)
    settle(driver)
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    check(not errors, "no console errors (%s)" % "; ".join(e["message"] for e in errors))
    if FIGURE and not os.path.exists(FIGURE):  # the page as it opens (docs/figures/viewer-bezier.png)
        driver.save_screenshot(FIGURE)
    # Markers off: the ridge lines and the colour map alone.
    driver.execute_script("for (const b of document.querySelectorAll('input[id^=jr-marker-]')) if (b.checked && b.id !== 'jr-marker-onLines') b.click();")
    settle(driver)
    _, data = pixels(driver)
    ridges = ridge_counts(data)
    colour = saturated(data)
    print("  ridge pixels by class", ridges, "colour-map pixels", colour)
    check(sum(ridges) > 300, "ridge-coloured pixels on the screen")
    check(colour > 5000, "colour-map pixels on the mesh")

    # Without the ridges (their antialiased edges are coloured too), shaded instead of coloured:
    # the colour-map pixels go.
    toggle_classes = "for (const b of document.querySelectorAll('input[id^=jr-class-]')) b.click();"
    driver.execute_script(toggle_classes)
    settle(driver)
    _, data = pixels(driver)
    coloured = saturated(data)
    driver.execute_script("const s = document.getElementById('jr-quantity'); s.value = 'shaded'; s.dispatchEvent(new Event('change'));")
    settle(driver)
    _, data = pixels(driver)
    shaded = saturated(data)
    check(shaded < 0.05 * coloured, "shaded: the colour-map pixels go (%d -> %d)" % (coloured, shaded))
    driver.execute_script("const s = document.getElementById('jr-quantity'); s.value = 'mean'; s.dispatchEvent(new Event('change'));")
    driver.execute_script(toggle_classes)
    settle(driver)

    # Turn the most visible class off: its pixels go, the others stay.
    k = max(range(4), key=lambda c: ridges[c])
    driver.find_element(By.ID, "jr-class-%d" % k).click()
    settle(driver)
    _, data = pixels(driver)
    after = ridge_counts(data)
    print("  class", k, "off:", after)
    check(after[k] < 0.1 * ridges[k], "class %d toggled off: %d -> %d pixels" % (k, ridges[k], after[k]))
    driver.find_element(By.ID, "jr-class-%d" % k).click()
    settle(driver)

    # Strength slider to the 90th percentile of the lines: fewer ridge pixels.
    before_segments = driver.execute_script("return window.jetridge.visibleSegments")
    driver.execute_script("const s = document.getElementById('jr-strength'); s.value = 90; s.dispatchEvent(new Event('input'));")
    settle(driver)
    _, data = pixels(driver)
    strong = ridge_counts(data)
    segments = driver.execute_script("return window.jetridge.visibleSegments")
    print("  strength >= 90th percentile:", strong, "segments", before_segments, "->", segments)
    check(segments < before_segments, "the slider drops segments")
    check(sum(strong) < 0.8 * sum(ridges), "the slider changes the picture: %d -> %d ridge pixels" % (sum(ridges), sum(strong)))
    driver.execute_script("const s = document.getElementById('jr-strength'); s.value = 0; s.dispatchEvent(new Event('input'));")
    settle(driver)

    # Principal directions on demand: drawn, no error.
    _, data = pixels(driver)
    driver.execute_script("document.getElementById('jr-directions').click();")  # below the panel's fold
    settle(driver)
    _, glyphs = pixels(driver)
    changed = sum(1 for p, q in zip(data, glyphs) if p != q)
    check(changed > 2000 and not driver.execute_script("return window.jetridge.errors.length"),
          "principal direction glyphs drawn (%d pixels changed)" % changed)
    driver.execute_script("document.getElementById('jr-directions').click();")  # below the panel's fold
    settle(driver)

    # Click a vertex near the middle of the screen that is visible there; the panel shows its k1, k2.
    canvas = driver.find_element(By.ID, "jr-canvas")
    w, h = canvas.size["width"], canvas.size["height"]
    vertex = driver.execute_script("""
      const api = window.jetridge, n = arguments[0], w = arguments[1], h = arguments[2];
      let best = -1, bd = Infinity;
      for (let v = 0; v < n; v += Math.max(1, Math.floor(n / 4000))) {
        const s = api.vertexToScreen(v);
        const d = Math.hypot(s.x - 0.6 * w, s.y - 0.5 * h);
        if (d < bd && api.pick(s.x, s.y) === v) { bd = d; best = v; }
      }
      return best;""", len(rows), w, h)
    check(vertex >= 0, "a visible vertex to click")
    pos = driver.execute_script("return window.jetridge.vertexToScreen(arguments[0])", vertex)
    ActionChains(driver).move_to_element_with_offset(canvas, int(round(pos["x"] - w / 2)), int(round(pos["y"] - h / 2))).click().perform()
    settle(driver)
    info = driver.find_element(By.ID, "jr-info").text
    print("  clicked vertex", vertex, "->", info.replace("\n", "; "))
    fields = dict(line.split(" ", 1) for line in info.splitlines() if " " in line)
    check(fields.get("vertex") == str(vertex), "the panel names the clicked vertex")
    for key in ("k1", "k2"):
        want = float(rows[vertex][key])
        got = float(fields[key])
        check(abs(got - want) <= 1e-5 * max(1.0, abs(want)), "%s shown %s = CSV %s" % (key, got, want))
    check("normal" in fields and "condition" in fields and "flags" in fields, "normal, condition and flags shown")


GRAPH_SURFACE = "domain -1 1 -1 1\nheight u^3 + 2*u*v^2 - v^3 + u^2*v + u*v\n"


def exercise_coarse(driver, cli, work):
    """A mesh above --coarse-above: the coarse copy drawn first and while the view is dragged, the
    full mesh once read and once the drag ends, both the same model on the screen."""
    from selenium.webdriver.common.action_chains import ActionChains
    print("large mesh with its coarse copy")
    mesh, quantities, page = (os.path.join(work, f) for f in ("grid.off", "grid.csv", "grid.html"))
    run([cli, "generate", "bezier", "-n", "150", "-o", mesh])
    run([cli, "curvature", mesh, "-o", quantities, "-q"])
    run([cli, "view", mesh, "--curvature", quantities, "--coarse-above", "10000", "-o", page, "-q"])
    driver.get("file://" + os.path.abspath(page))
    wait_ready(driver)
    settle(driver)
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    check(not errors, "no console errors (%s)" % "; ".join(e["message"] for e in errors))
    api = driver.execute_script("return {first: window.jetridge.firstDrawn, now: window.jetridge.drawn, "
                                "full: window.jetridge.fullFrameMs, firstMs: window.jetridge.firstFrameMs}")
    check(api["first"] == "coarse" and api["now"] == "full", "first frame coarse, then the full mesh (%s, %s)" % (api["first"], api["now"]))
    check(api["full"] >= api["firstMs"], "the full mesh comes after the first frame (%.0f ms, %.0f ms)" % (api["firstMs"], api["full"]))
    driver.execute_script("window.jetridge.draw.coarseWhileMoving = true")
    canvas = driver.find_element("id", "jr-canvas")
    ActionChains(driver, duration=0).move_to_element(canvas).click_and_hold().move_by_offset(12, 4).perform()
    settle(driver)
    moving = driver.execute_script("return window.jetridge.drawn")
    _, coarse = pixels(driver)
    ActionChains(driver, duration=0).release().perform()
    settle(driver)
    after = driver.execute_script("return window.jetridge.drawn")
    _, full = pixels(driver)
    check(moving == "coarse" and after == "full", "the coarse copy while dragging, the full mesh after (%s, %s)" % (moving, after))
    background = (27, 29, 34)
    on = lambda p: abs(p[0] - background[0]) + abs(p[1] - background[1]) + abs(p[2] - background[2]) > 30
    a = [on(p) for p in coarse]
    b = [on(p) for p in full]
    both = sum(1 for x, y in zip(a, b) if x and y)
    either = sum(1 for x, y in zip(a, b) if x or y)
    changed = sum(1 for p, q in zip(coarse, full) if p != q)
    check(either > 20000 and both / either > 0.97, "the same model on the screen: silhouettes overlap %.3f of %d pixels" % (both / either, either))
    check(changed > 100, "a different mesh drawn: %d pixels differ" % changed)
    check(saturated(coarse) > 0.5 * saturated(full), "the coarse copy has the colour map (%d, %d pixels)" % (saturated(coarse), saturated(full)))
    v = driver.execute_script("const r = document.getElementById('jr-canvas').getBoundingClientRect();"
                              "return window.jetridge.pick(r.left + 0.6 * r.width, r.top + 0.5 * r.height)")
    check(v >= 0 and "k1" in driver.execute_script("return window.jetridge.vertexInfo(arguments[0])", v),
          "picking on the full mesh (vertex %d)" % v)


def exercise_graph(driver, cli, work):
    print("parametric surface with its certified graph")
    surf, graph, page = (os.path.join(work, f) for f in ("cubic.surf", "cubic-graph.json", "cubic.html"))
    with open(surf, "w") as f:
        f.write(GRAPH_SURFACE)
    run([cli, "polysurf", "topology", surf, "--json", graph])
    run([cli, "view", surf, "--topology", graph, "--grid", "120", "-o", page, "-q"])
    with open(graph) as f:
        g = json.load(f)
    driver.get("file://" + os.path.abspath(page))
    wait_ready(driver)
    settle(driver)
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    check(not errors, "no console errors (%s)" % "; ".join(e["message"] for e in errors))
    shown = driver.execute_script("return window.jetridge.graph")
    check(shown["vertices"] == len(g["vertices"]) and shown["edges"] == len(g["edges"]),
          "the page holds the graph's %d vertices and %d edges" % (len(g["vertices"]), len(g["edges"])))
    for kind in ("umbilic-3", "umbilic-1", "purple", "critical"):
        check(shown["counts"][kind] == g["counts"][kind], "%s vertices: %d as in the JSON" % (kind, g["counts"][kind]))
    blue = sum(1 for e in g["edges"] if e["color"] == "blue")
    red = sum(1 for e in g["edges"] if e["color"] == "red")
    _, data = pixels(driver)
    on = ridge_counts(data)
    print("  edge pixels (blue, red)", on[0], on[2], "of", blue, "blue and", red, "red edges")
    check(on[0] > 100 and on[2] > 100, "blue and red edge pixels on the surface")
    driver.find_element("id", "jr-graph").click()
    settle(driver)
    _, data = pixels(driver)
    off = ridge_counts(data)
    check(off[0] + off[2] < 0.1 * (on[0] + on[2]), "graph hidden: its pixels go (%d -> %d)" % (on[0] + on[2], off[0] + off[2]))
    driver.find_element("id", "jr-graph").click()
    settle(driver)

    vertex0 = driver.execute_script("return window.jetridge.vertexToScreen(0)")
    driver.find_element("id", "jr-domain").click()
    settle(driver)
    _, flat = pixels(driver)
    changed = sum(1 for p, q in zip(data, flat) if p != q)
    check(changed > 20000, "the domain view changes the picture (%d pixels)" % changed)
    dom = ridge_counts(flat)
    check(dom[0] > 100 and dom[2] > 100, "blue and red edges over the domain")
    # Over the domain, u to the right and v upward: the marked vertices' screen order is their (u, v) order.
    marked = [i for i, v in enumerate(g["vertices"]) if v["kind"] in ("umbilic-3", "umbilic-1", "purple")]
    pos = {i: driver.execute_script("return window.jetridge.graphVertexToScreen(arguments[0])", i) for i in marked}
    pairs = bad = 0
    for i in marked:
        for j in marked:
            du = g["vertices"][j]["u"] - g["vertices"][i]["u"]
            dv = g["vertices"][j]["v"] - g["vertices"][i]["v"]
            if du > 0.05:
                pairs += 1
                bad += pos[j]["x"] <= pos[i]["x"]
            if dv > 0.05:
                pairs += 1
                bad += pos[j]["y"] >= pos[i]["y"]
    check(pairs > 10 and bad == 0, "the domain view keeps the (u, v) order of %d vertex pairs" % pairs)
    driver.find_element("id", "jr-domain").click()
    settle(driver)
    back = driver.execute_script("return window.jetridge.vertexToScreen(0)")
    check(abs(back["x"] - vertex0["x"]) < 1 and abs(back["y"] - vertex0["y"]) < 1, "back on the surface, the view is restored")
    if FIGURE_GRAPH:
        driver.find_element("id", "jr-domain").click()
        settle(driver)
        driver.save_screenshot(FIGURE_GRAPH)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--keep", help="keep the pages and screenshots in this directory")
    ap.add_argument("--figure", help="save the Bezier page as it opens to this PNG")
    ap.add_argument("--figure-graph", help="save the certified graph's page over the domain to this PNG")
    args = ap.parse_args()
    global FIGURE, FIGURE_GRAPH
    FIGURE, FIGURE_GRAPH = args.figure, args.figure_graph
    driver, profile = browser()
    work = args.keep or tempfile.mkdtemp(prefix="jetridge-view-test-")
    os.makedirs(work, exist_ok=True)
    try:
        bez = os.path.join(work, "bezier.off")
        run([args.cli, "generate", "bezier", "-n", "120", "-o", bez])
        exercise(driver, *page_for(args.cli, bez, work, "bezier"), "bezier grid")
        tarball = "/usr/share/doc/libcgal-dev/data.tar.gz"
        if os.path.exists(tarball):
            with tarfile.open(tarball) as t:
                member = t.getmember("data/meshes/fandisk.off")
                with open(os.path.join(work, "fandisk.off"), "wb") as out:
                    out.write(t.extractfile(member).read())
            exercise(driver, *page_for(args.cli, os.path.join(work, "fandisk.off"), work, "fandisk", ["--rings", "3"]), "fandisk")
        else:
            print("fandisk: skipped (no %s)" % tarball)
        exercise_graph(driver, args.cli, work)
        exercise_coarse(driver, args.cli, work)
    finally:
        if args.keep:
            for i, img in enumerate(SHOTS):
                img.save(os.path.join(work, "shot-%02d.png" % i))
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    print("viewer browser test passed")


if __name__ == "__main__":
    main()
