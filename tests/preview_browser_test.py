#!/usr/bin/env python3
"""`stipple preview` in a real browser (Debian's chromium, chromium-driver, python3-selenium).

Starts the server on a free loopback port, loads the page, drags the point-count
slider and checks that the drawing changes and its mark count follows, that a move
draws a draft (no relaxation) and letting go the full picture, switches the style, exports an SVG and checks it equals byte for byte what the page's command
line writes when run, drops a broken file and checks the message, measures the time
from a slider's event to the new picture painted (draft and full), saves screenshots, and stops
the server. Exit 77 (a ctest skip) when the browser or Selenium is missing.

    preview_browser_test.py --stipple build/stipple --image photo.png [--screenshots DIR]
"""
import argparse
import json
import math
import os
import select
import shlex
import shutil
import socket
import signal
import statistics
import subprocess
import sys
import tempfile
import time

SKIP = 77


def fail(message):
    raise AssertionError(message)


def wait_for(driver, script, timeout=120, what="the page"):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = driver.execute_script(script)
        if value:
            return value
        time.sleep(0.02)
    fail("timed out waiting for " + what + ": " + script)


def start_server(stipple, work, image):
    server = subprocess.Popen([stipple, "preview", image, "--port", "0"], cwd=work, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
    ready, _, _ = select.select([server.stdout], [], [], 60)
    line = server.stdout.readline().strip() if ready else ""
    if not line.startswith("http://127.0.0.1:"):
        server.kill()
        fail("the server printed %r, not its address (stderr: %s)" % (line, server.stderr.read()))
    return server, line


def browser(download_dir):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium")
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=1280,760", "--no-proxy-server", "--disable-extensions"):
        options.add_argument(flag)
    options.add_experimental_option("prefs", {"download.default_directory": download_dir,
                                              "download.prompt_for_download": False})
    driver = webdriver.Chrome(service=Service(executable_path=shutil.which("chromedriver")), options=options)
    driver.execute_cdp_cmd("Page.setDownloadBehavior", {"behavior": "allow", "downloadPath": download_dir})
    return driver


def renders(driver):
    return driver.execute_script("return window.stipplePreview.renders")


def wait_for_render(driver, after, what):
    wait_for(driver, "return window.stipplePreview.renders > %d && !window.stipplePreview.busy" % after,
             what=what)
    return driver.execute_script("return window.stipplePreview.lastReport")


def drawing_text(driver):
    return driver.execute_async_script(
        "const done = arguments[0]; window.stipplePreview.lastBlob.text().then(done);")


def marks(svg):
    return svg.count("<circle") + svg.count("<rect") + svg.count("<ellipse") + svg.count("<path")


def command_line(driver):
    return driver.find_element("id", "commandline").text


def run_shown_command(stipple, work, shown, output):
    words = shlex.split(shown)
    if words[0] != "stipple":
        fail("the command line box does not start with stipple: " + shown)
    return subprocess.run([stipple] + words[1:] + ["-o", output], cwd=work, capture_output=True, text=True)


def screenshot(driver, folder, name):
    if folder:
        os.makedirs(folder, exist_ok=True)
        driver.save_screenshot(os.path.join(folder, name))


def check_slider(driver):
    from selenium.webdriver.common.action_chains import ActionChains
    before_svg = drawing_text(driver)
    slider = driver.find_element("name", "points")
    count = renders(driver)
    ActionChains(driver).click_and_hold(slider).move_by_offset(-60, 0).release().perform()
    report = wait_for_render(driver, count, "the drawing after the slider moved")
    wanted = int(driver.find_element("name", "points-value").get_attribute("value"))
    wait_for(driver, "return window.stipplePreview.lastReport.points == %d && !window.stipplePreview.lastReport.draft"
             % wanted, what="the full drawing once the drag ended")
    svg = drawing_text(driver)
    if wanted == 20000 or svg == before_svg:
        fail("the drawing did not change when the slider moved (points %d)" % wanted)
    if marks(svg) != wanted or driver.execute_script("return window.stipplePreview.lastReport.points") != wanted:
        fail("the drawing has %d marks, the slider says %d" % (marks(svg), wanted))
    if "-n %d" % wanted not in command_line(driver) and "--points %d" % wanted not in command_line(driver):
        fail("the command line does not show the count: " + command_line(driver))
    print("slider: %d points, %d marks drawn (report %s)" % (wanted, marks(svg), json.dumps(report)))
    return wanted


def check_style(driver):
    from selenium.webdriver.support.ui import Select
    count = renders(driver)
    Select(driver.find_element("name", "style")).select_by_value("squares")
    wait_for_render(driver, count, "the squares drawing")
    svg = drawing_text(driver)
    if "--style squares" not in command_line(driver) or svg.count("<circle") != 0:
        fail("switching to squares: command %r, %d circles" % (command_line(driver), svg.count("<circle")))
    print("style: squares, %d marks" % marks(svg))


def check_export(driver, stipple, work, downloads):
    shown = command_line(driver)
    driver.find_element("id", "export-svg").click()
    path = os.path.join(downloads, "photo.svg")
    end = time.monotonic() + 120
    while not os.path.exists(path) and time.monotonic() < end:
        time.sleep(0.1)
    time.sleep(0.5)  # the download is renamed into place when complete
    exported = open(path, "rb").read()
    run = run_shown_command(stipple, work, shown, "cli.svg")
    if run.returncode != 0:
        fail("the shown command failed: %s: %s" % (shown, run.stderr))
    if exported != open(os.path.join(work, "cli.svg"), "rb").read():
        fail("the exported SVG differs from what `%s -o cli.svg` writes" % shown)
    print("export: %d bytes, equal to `%s -o cli.svg`" % (len(exported), shown))


def check_error_messages(driver, stipple, work, folder):
    broken = b"this is not a PNG file\n"
    with open(os.path.join(work, "broken.png"), "wb") as f:
        f.write(broken)
    expected = subprocess.run([stipple, "broken.png", "-o", "x.svg"], cwd=work, capture_output=True,
                              text=True).stderr.splitlines()[0]
    errors = driver.execute_script("return window.stipplePreview.errors")
    driver.execute_script("""
        const data = new DataTransfer();
        data.items.add(new File([arguments[0]], 'broken.png', {type: 'image/png'}));
        document.querySelector('main').dispatchEvent(new DragEvent('drop', {dataTransfer: data, bubbles: true}));
    """, broken.decode())
    wait_for(driver, "return window.stipplePreview.errors > %d" % errors, what="the broken file's message")
    shown = driver.find_element("id", "error").text
    if shown != expected:
        fail("dropped broken.png: the page says %r, the command line %r" % (shown, expected))
    print("broken file: %s" % shown)
    screenshot(driver, folder, "preview-error.png")
    box = driver.find_element("name", "points-value")
    box.clear()
    box.send_keys("1000000000\n")
    wait_for(driver, "return document.getElementById('error').textContent.includes('out of range')",
             what="the range error")
    expected = subprocess.run([stipple, "photo.png", "-n", "1000000000", "-o", "x.svg"], cwd=work,
                              capture_output=True, text=True).stderr.splitlines()[0]
    if driver.find_element("id", "error").text != expected:
        fail("huge count: %r, the command line %r" % (driver.find_element("id", "error").text, expected))
    print("huge count: %s" % expected)


def set_points(driver, points):
    """A move of the point-count slider as the page sees one while it is dragged (its input event)."""
    driver.execute_script("""
        const s = document.getElementsByName('points')[0];
        s.value = Math.log10(arguments[0]);
        s.dispatchEvent(new Event('input'));
    """, points)


def release_points(driver):
    """The point-count slider let go (its change event)."""
    driver.execute_script("document.getElementsByName('points')[0].dispatchEvent(new Event('change'))")


def check_draft(driver, folder):
    """A drag draws a draft (no relaxation), letting go the full picture; the command line is always the full one."""
    count = renders(driver)
    set_points(driver, 3000)
    draft = wait_for_render(driver, count, "the draft while the slider moves")
    shown = command_line(driver)
    wanted = int(driver.find_element("name", "points-value").get_attribute("value"))  # the slider's step rounds
    if not draft.get("draft") or draft["relax_iterations"] != 0 or draft["points"] != wanted:
        fail("a slider move did not draw a %d-point draft without relaxation: %s" % (wanted, json.dumps(draft)))
    if "--relax" in shown or "DRAFT" not in driver.find_element("id", "times").text:
        fail("the draft is not marked, or the command line is not the full settings: %r" % shown)
    formats = driver.execute_script("return [document.getElementById('display-format').value, "
                                    "window.stipplePreview.timings.at(-1).format]")
    if formats != ["svg", "png"]:
        fail("with the picture as %s the draft was a %s, not a PNG" % tuple(formats))
    screenshot(driver, folder, "preview-draft.png")
    count = renders(driver)
    release_points(driver)
    full = wait_for_render(driver, count, "the full picture once the slider is let go")
    if driver.execute_script("return window.stipplePreview.timings.at(-1).format") != "svg":
        fail("the full picture once the slider is let go is not the SVG the page shows")
    if full.get("draft") or full["relax_iterations"] == 0 or command_line(driver) != shown:
        fail("letting go did not draw the full picture of the shown command line: %s" % json.dumps(full))
    print("draft: %d points, relax %d; full: relax %d; command line %s" % (draft["points"], draft["relax_iterations"],
                                                                         full["relax_iterations"], shown))


def server_ms(report):
    return report["load_ms"] + report["sample_ms"] + report["relax_ms"] + report["draw_ms"] + report["read_ms"]


def summary(points, picture, kind, page, server, shown):
    result = {"points": points, "picture": picture, "kind": kind, "shown_as": shown, "runs": len(page),
              "median_ms": statistics.median(page), "min_ms": min(page), "max_ms": max(page),
              "server_median_ms": statistics.median(server)}
    print("latency %s %d points, %s (a %s): median %.0f ms (min %.0f, max %.0f) from the slider's event to the "
          "picture painted; server %.0f ms" % (picture, points, kind, shown, result["median_ms"], result["min_ms"],
                                               result["max_ms"], result["server_median_ms"]))
    return result


def measure_latency(driver, points, picture, runs):
    """Each change as a drag ends: an input event (the draft), then the change event (the full picture)."""
    from selenium.webdriver.support.ui import Select
    Select(driver.find_element("id", "display-format")).select_by_value(picture)  # its request is overtaken
    times = {"draft": ([], [], set()), "full": ([], [], set())}
    for i in range(runs):
        wanted = round(10 ** (math.log10(points) + (0.001 if i % 2 else -0.001)))
        for kind, event in (("draft", set_points), ("full", release_points)):
            count = renders(driver)
            event(driver, wanted) if kind == "draft" else event(driver)
            wanted = int(driver.find_element("name", "points-value").get_attribute("value"))  # the slider's step
            report = wait_for_render(driver, count, "the %s drawing of %d points" % (kind, wanted))
            last = driver.execute_script("return window.stipplePreview.timings.at(-1)")
            if bool(last["draft"]) != (kind == "draft") or report["points"] != wanted:
                fail("wanted the %s drawing of %d points, got %s" % (kind, wanted, json.dumps(last)))
            times[kind][0].append(last["ms"])
            times[kind][1].append(server_ms(report))
            times[kind][2].add(last["format"])
    return [summary(points, picture, kind, page, server, "/".join(sorted(shown)).upper())
            for kind, (page, server, shown) in times.items()]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stipple", required=True)
    parser.add_argument("--image", required=True, help="a photo (the latency figures want 512x512)")
    parser.add_argument("--screenshots", default=os.environ.get("STIPPLE_SCREENSHOTS", ""))
    parser.add_argument("--latency-runs", type=int, default=int(os.environ.get("STIPPLE_LATENCY_RUNS", "15")))
    parser.add_argument("--latency-out", default="", help="write the latency medians here as JSON")
    parser.add_argument("--png-200k-runs", type=int, default=None,
                        help="runs at 200 000 points as a PNG picture (default: a third of --latency-runs, "
                             "at least 1; ctest gives 0: the 20 000-point runs check the same)")
    parser.add_argument("--svg-20k-runs", type=int, default=None,
                        help="runs at 20 000 points as an SVG picture (default: --latency-runs; ctest gives 0: "
                             "the first drawing and the draft check paint the SVG picture, and its full "
                             "drawing alone took 5-6 s of a 28 s run here)")
    parser.add_argument("--svg-200k-runs", type=int, default=0,
                        help="also time 200 000 points as an SVG picture (slow in the browser)")
    args = parser.parse_args()
    try:
        import selenium  # noqa: F401
    except ImportError:
        print("SKIP: python3-selenium is not installed (scripts/setup.sh installs it)")
        return SKIP
    if not shutil.which("chromium") or not shutil.which("chromedriver"):
        print("SKIP: chromium or chromium-driver is not installed (scripts/setup.sh installs them)")
        return SKIP
    try:  # chromedriver reaches chromium's DevTools as "localhost"; a bare chroot has no /etc/hosts
        socket.getaddrinfo("localhost", None)
    except socket.gaierror:
        print("SKIP: the name localhost does not resolve here (no /etc/hosts), which chromedriver needs")
        return SKIP
    stipple = os.path.abspath(args.stipple)
    work = tempfile.mkdtemp(prefix="stipple-browser-")
    downloads = os.path.join(work, "downloads")
    os.makedirs(downloads)
    shutil.copy(args.image, os.path.join(work, "photo.png"))
    server, url = start_server(stipple, work, "photo.png")
    driver = None
    try:
        driver = browser(downloads)
        driver.set_script_timeout(120)
        driver.get(url)
        wait_for_render(driver, 0, "the first drawing")
        screenshot(driver, args.screenshots, "preview-drawing.png")
        from selenium.webdriver.support.ui import Select
        Select(driver.find_element("id", "display-format")).select_by_value("svg")  # the marks, as text
        wait_for_render(driver, 1, "the first drawing as SVG")
        first = drawing_text(driver)
        if marks(first) != 20000:
            fail("the first drawing has %d marks, not the default 20000" % marks(first))
        check_slider(driver)
        check_draft(driver, args.screenshots)
        check_style(driver)
        check_export(driver, stipple, work, downloads)
        count = renders(driver)
        driver.find_element("css selector", "input[name=view][value=importance]").click()
        wait_for_render(driver, count, "the importance map")
        screenshot(driver, args.screenshots, "preview-importance.png")
        driver.find_element("css selector", "input[name=view][value=drawing]").click()
        check_error_messages(driver, stipple, work, args.screenshots)
        Select(driver.find_element("name", "style")).select_by_value("dots")
        latency = []
        for points, picture, runs in ((20000, "png", args.latency_runs),
                                      (20000, "svg", args.latency_runs if args.svg_20k_runs is None
                                       else args.svg_20k_runs),
                                      (200000, "png", max(1, args.latency_runs // 3)
                                       if args.png_200k_runs is None else args.png_200k_runs),
                                      (200000, "svg", args.svg_200k_runs)):
            if runs:
                latency += measure_latency(driver, points, picture, runs)
        if args.latency_out:
            with open(args.latency_out, "w") as f:
                json.dump(latency, f, indent=1)
        if server.poll() is not None:
            fail("the server stopped during the test")
    finally:
        if driver:
            driver.quit()
        server.send_signal(signal.SIGTERM)
        try:
            server.wait(30)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()
        shutil.rmtree(work, ignore_errors=True)
    if server.returncode != 0:
        fail("the server exited with %d after TERM" % server.returncode)
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
