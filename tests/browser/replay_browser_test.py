#!/usr/bin/env python3
"""Opens `bgonav sim --html` and `bgonav plan --html` pages in headless Chromium and checks, at given times, that
the UAV and every mover are drawn where the simulation's JSON says: from the page's own canvas readback (its
self-check in <pre id="bgonav-check">), against pixel positions this test computes from `sim --json`, and in a
screenshot PNG. Also: no script error and no console error, no network reference, the failed runs marked, the
page of a 100 x 100 m, 60 s run at 10 Hz under 1 MB.

Usage: replay_browser_test.py BGONAV SOURCE_DIR. Exit 77 (skipped) when no Chromium is installed."""
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from png_pixels import pixel, read_png  # noqa: E402

UAV = (0, 80, 255)
MOVER = (255, 127, 0)
failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message)


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def chromium(browser, profile, url, mode, out=None):
    """Runs headless Chromium on url; mode 'dom' returns (dom, log), 'shot' writes the screenshot to out."""
    args = [browser, "--headless", "--disable-gpu", "--no-sandbox", "--user-data-dir=" + profile,
            "--force-device-scale-factor=1", "--window-size=1100,820", "--hide-scrollbars",
            "--virtual-time-budget=4000", "--enable-logging=stderr", "--v=0", "--no-first-run"]
    args += ["--dump-dom"] if mode == "dom" else ["--screenshot=" + out]
    proc = subprocess.run(args + [url], capture_output=True, text=True, timeout=120)
    return proc.stdout, proc.stderr


def console_errors(log):
    """Console messages of the page that are errors (Chromium logs them as CONSOLE lines)."""
    return [line for line in log.splitlines() if "CONSOLE" in line and
            re.search(r"error|uncaught|exception", line, re.IGNORECASE)]


def page_check(dom):
    m = re.search(r'<pre id="bgonav-check">(.*?)</pre>', dom, re.DOTALL)
    if not m or not m.group(1).strip():
        return None
    return json.loads(html.unescape(m.group(1)))


def nearest_index(times, t):
    return min(range(len(times)), key=lambda k: (abs(times[k] - t), k))


def expected_pixel(check, x, y):
    b, s, pad = check["bounds"], check["scale"], check["pad"]
    return pad + (x - b[0]) * s, pad + (b[3] - y) * s


def overlaps_uav(uav, centre, size, radius_px_world):
    """True when the mover's centre is within reach of the UAV's disc (then the UAV may cover it)."""
    return abs(uav[0] - centre[0]) <= size[0] / 2 + radius_px_world and \
        abs(uav[1] - centre[1]) <= size[1] / 2 + radius_px_world


def close_colour(got, want, tolerance=12):
    return all(abs(a - b) <= tolerance for a, b in zip(got, want))


def check_time(browser, profile, page, sim, run, t, workdir, uav_radius):
    tag = f"{os.path.basename(page)} run {run} t={t}"
    url = "file://" + page + f"#t={t}&run={run}"
    dom, log = chromium(browser, profile, url, "dom")
    check = page_check(dom)
    if check is None:
        fail(f"{tag}: the page wrote no self-check (script did not run?)")
        return
    if 'data-errors="0"' not in dom or check.get("errors", 1) != 0:
        fail(f"{tag}: script errors: {re.findall(r'<pre id=.errors.>(.*?)</pre>', dom, re.DOTALL)}")
    for line in console_errors(log):
        fail(f"{tag}: console error: {line}")
    if check.get("devicePixelRatio") != 1:
        fail(f"{tag}: devicePixelRatio {check.get('devicePixelRatio')}, the pixel checks assume 1")

    rec = sim["runs"][run]
    times = [row[0] for row in rec["trajectory"]]
    k = nearest_index(times, t)
    if check["run"] != run or check["index"] != k:
        fail(f"{tag}: the page shows run {check['run']} sample {check['index']}, expected run {run} sample {k}")
        return
    x, y = rec["trajectory"][k][1], rec["trajectory"][k][2]
    # the UAV's disc is at least 6 px across on the page: the reach within which it may hide a mover
    reach = max(uav_radius, 6.0 / check["scale"])
    items = [("UAV", (x, y), UAV, check["uav"], None)]
    for m, track in enumerate(rec["obstacles"]):
        items.append((f"mover {m}", tuple(track[k]), MOVER, check["movers"][m], check["movers"][m]["size"]))

    shot = os.path.join(workdir, f"shot_{run}_{t}.png")
    chromium(browser, profile, url, "shot", shot)
    png = read_png(shot)
    checked = 0
    for name, world, colour, drawn, size in items:
        if size is not None and overlaps_uav((x, y), world, size, reach):
            print(f"  {tag}: {name} touches the UAV's disc at this time, its pixel is not checked")
            continue
        if size is not None and any(o is not drawn and
                                    abs(o["world"][0] - world[0]) < (o["size"][0] + size[0]) / 2 and
                                    abs(o["world"][1] - world[1]) < (o["size"][1] + size[1]) / 2
                                    for o in check["movers"]):
            print(f"  {tag}: {name} overlaps another mover at this time, its pixel is not checked")
            continue
        ex, ey = expected_pixel(check, *world)
        if abs(drawn["world"][0] - world[0]) > 0.006 or abs(drawn["world"][1] - world[1]) > 0.006:
            fail(f"{tag}: {name} drawn at world {drawn['world']}, the JSON says {list(world)}")
        if abs(drawn["px"][0] - ex) > 0.5 or abs(drawn["px"][1] - ey) > 0.5:
            fail(f"{tag}: {name} drawn at pixel {drawn['px']}, expected ({ex:.1f}, {ey:.1f})")
        if not drawn["ok"] or not close_colour(drawn["colour"], colour):
            fail(f"{tag}: canvas readback at {name}'s pixel is {drawn['colour']}, expected {list(colour)}")
        got = pixel(png, int(ex), int(ey))
        if not close_colour(got, colour):
            fail(f"{tag}: screenshot pixel ({int(ex)}, {int(ey)}) at {name} is {got}, expected {colour}")
        checked += 1
        print(f"  {tag}: {name} at world ({world[0]:.2f}, {world[1]:.2f}) = pixel ({ex:.1f}, {ey:.1f}): "
              f"canvas {drawn['colour']}, screenshot {list(got)}")
    if checked < 2:
        fail(f"{tag}: fewer than two objects could be checked")


def run_sim(bgonav, scenario, out, runs, extra=()):
    subprocess.run([bgonav, "sim", scenario, "--runs", str(runs), "--quiet", "--json", out + ".json",
                    "--html", out + ".html", *extra], check=True, timeout=300, stdout=subprocess.DEVNULL)
    with open(out + ".json") as f:
        return json.load(f)


def static_page_checks(page, expect_failed):
    with open(page, encoding="utf-8") as f:
        text = f.read()
    for pattern in (r"https?://", r"<script[^>]+src=", r"<link\b", r"@import", r"url\("):
        if re.search(pattern, text):
            fail(f"{page}: refers to something outside the page ({pattern})")
    return len(text.encode("utf-8"))


def main():
    bgonav, source = sys.argv[1], sys.argv[2]
    browser = find_chromium()
    if not browser:
        print("SKIPPED: no chromium on this machine (scripts/install-deps.sh --browser-tests installs it)")
        return 77
    workdir = tempfile.mkdtemp(prefix="bgonav_browser_")
    profile = os.path.join(workdir, "profile")
    t6 = os.path.join(source, "maps", "t6_fusion_dynamic.yaml")

    # A normal page: several successful runs.
    sim = run_sim(bgonav, t6, os.path.join(workdir, "t6"), 3)
    page = os.path.join(workdir, "t6.html")
    static_page_checks(page, False)
    for run, t in ((1, 12.3), (1, 3.0), (2, 25.0), (0, 36.6)):
        check_time(browser, profile, page, sim, run, t, workdir, sim["uav_radius"])

    # 60 s runs at 10 Hz on the 100 x 100 m map, timed out: the size bound and the failure marks.
    with open(t6) as f:
        text = f.read()
    slow = os.path.join(workdir, "t6_slow.yaml")
    with open(slow, "w") as f:
        f.write(text.replace("  goal_tolerance: 1.0", "  goal_tolerance: 1.0\n  time_limit: 60"))
    sim60 = run_sim(bgonav, slow, os.path.join(workdir, "t6_slow"), 2, ["--set", "max_speed=1"])
    page60 = os.path.join(workdir, "t6_slow.html")
    size = static_page_checks(page60, True)
    steps = [len(r["trajectory"]) for r in sim60["runs"]]
    per_run = size / len(steps)  # the map and the script counted in every run: an upper bound
    print(f"page of {len(steps)} runs of {[r['sim_time_s'] for r in sim60['runs']]} s ({steps} samples, "
          f"{len(sim60['runs'][0]['obstacles'])} movers): {size} bytes, {per_run / 1024:.0f} kB per run")
    if any(r["outcome"] != "timeout" for r in sim60["runs"]):
        fail(f"the slowed runs should time out, got {[r['outcome'] for r in sim60['runs']]}")
    if per_run >= 1024 * 1024:
        fail(f"a 60 s run takes {per_run} bytes of the page, expected well under 1 MB")
    dom, log = chromium(browser, profile, "file://" + page60 + "#t=59.9&run=1", "dom")
    marked = re.findall(r'<option value="(\d)" class="failed">([^<]*)</option>', dom)
    if len(marked) != 2 or not all("timeout" in label for _, label in marked):
        fail(f"the timed-out runs are not marked in the run list: {marked}")
    if 'id="status" class="failed"' not in dom:
        fail("the status line of a timed-out run is not marked")
    check_time(browser, profile, page60, sim60, 1, 59.9, workdir, sim60["uav_radius"])

    # Runs without a global path have no flight: the page says so, without a script error.
    nopath = os.path.join(workdir, "nopath")
    run_sim(bgonav, t6, nopath, 1, ["--global-time", "0.000001"])
    dom, log = chromium(browser, profile, "file://" + nopath + ".html#t=3", "dom")
    check = page_check(dom)
    if check is None or check["errors"] != 0 or 'data-errors="0"' not in dom or console_errors(log):
        fail(f"page of a run without a global path: self-check {check}, console {console_errors(log)}")
    if not re.search(r'<div id="status" class="failed">FAILED: no_global_path', dom):
        fail("page of a run without a global path: the failure is not shown")

    # A planning page with trees.
    plan_page = os.path.join(workdir, "plan.html")
    subprocess.run([bgonav, "plan", os.path.join(source, "maps", "t3_bidirectional.yaml"), "-p", "rrt-connect",
                    "--runs", "2", "--quiet", "--html", plan_page], check=True, timeout=120, stdout=subprocess.DEVNULL)
    static_page_checks(plan_page, False)
    dom, log = chromium(browser, profile, "file://" + plan_page + "#run=1", "dom")
    check = page_check(dom)
    if check is None or check["kind"] != "plan" or check["run"] != 1 or check["errors"] != 0:
        fail(f"plan page: self-check {check}")
    for line in console_errors(log):
        fail(f"plan page: console error: {line}")
    with open(plan_page) as f:
        if not re.search(r'"tree":\[\d', f.read()):
            fail("plan page: no tree edges in the data")

    if failures:
        print(f"{len(failures)} failures; pages and screenshots kept in {workdir}")
        return 1
    shutil.rmtree(workdir, ignore_errors=True)
    print("all browser checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
