#!/usr/bin/env python3
"""The replay page in a real browser: Debian's headless chromium, driven from the command line.

Usage: test_replay_page_browser.py TAMP_BINARY WORK_DIR

Makes traces of a small geometric clutter run, of 64-object symbolic runs (TMP-IDAN and lama), of
the first graph of a 64-object geometric run, of a 4-disk Hanoi run and of a 24-object
multi_clutter run, renders their pages, and opens each with `#test`: the page then steps to the
end with its step control, compares the object poses it shows with the trace's and times 60 frames, writing the results into
its #test-result element, which `--dump-dom` returns. A screenshot of the page at its end must
not be blank (pixel statistics). Console errors fail the test: the page collects window errors,
rejections and console.error, and chromium's own log is searched for uncaught errors.

Exits 77 (ctest's SKIP_RETURN_CODE) with a message when chromium is not installed, except under
CI (CI=true, as .ci/run runs), whose install step puts chromium there: then it fails.
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

SKIP = 77


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def chromium_binary():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def chromium(binary, args, timeout=180):
    # Root needs --no-sandbox; SwiftShader is the software WebGL of a machine without a GPU.
    base = [binary, "--headless", "--no-sandbox", "--disable-gpu-sandbox", "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader", "--no-first-run", "--disable-extensions",
            "--enable-logging=stderr", "--v=0", "--window-size=960,720"]
    return subprocess.run(base + args, capture_output=True, text=True, timeout=timeout)


def png_pixels(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit RGB or RGBA PNG, standard library only."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + ": not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour = header[0], header[1], header[2], header[3]
    if depth != 8 or colour not in (2, 6):
        fail("%s: PNG bit depth %d colour type %d not read by this test" % (path, depth, colour))
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, previous, i = [], bytearray(stride), 0
    for _ in range(height):
        kind = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = previous[x]
            c = previous[x - bpp] if x >= bpp else 0
            if kind == 1:
                line[x] = (line[x] + a) & 255
            elif kind == 2:
                line[x] = (line[x] + b) & 255
            elif kind == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, bpp, rows


def canvas_statistics(path):
    """Distinct colours and the share of pixels unlike the background, over the canvas area."""
    width, height, bpp, rows = png_pixels(path)
    background = rows[2][2 * bpp:2 * bpp + 3]
    colours, differing, total = set(), 0, 0
    for y in range(0, height - 80, 2):  # the control bar is the bottom 74 pixels
        row = rows[y]
        for x in range(0, width, 2):
            pixel = row[x * bpp:x * bpp + 3]
            colours.add(pixel)
            total += 1
            if sum(abs(pixel[k] - background[k]) for k in range(3)) > 30:
                differing += 1
    return len(colours), differing / max(total, 1)


def run(cmd):
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    if result.returncode != 0:
        fail("%s exited %d:\n%s%s" % (" ".join(cmd), result.returncode, result.stdout, result.stderr))
    return result


def check_page(binary, tamp, work, name, run_args):
    trace = os.path.join(work, name + ".json")
    page = os.path.join(work, name + ".html")
    # Exit 5 (a limit) still writes the trace: the 64-object geometric run stops at its depth limit.
    result = subprocess.run([tamp, "run", "--out",
                             os.path.join(work, name + ".jsonl"), "--trace", trace] + run_args,
                            capture_output=True, text=True, timeout=900)
    if result.returncode not in (0, 4, 5) or not os.path.exists(trace):
        fail("tamp run %s exited %d:\n%s" % (" ".join(run_args), result.returncode, result.stderr))
    run([tamp, "render", trace, "--html", page])
    expected_steps = len(json.load(open(trace))["steps"])
    url = "file://" + os.path.abspath(page) + "#test"

    dom = chromium(binary, ["--dump-dom", url])
    found = re.search(r'<pre id="test-result">(.*?)</pre>', dom.stdout, re.S)
    if not found or not found.group(1).strip():
        fail("%s: the page wrote no test result (chromium exit %d)\n%s" %
             (name, dom.returncode, dom.stderr[-3000:]))
    result = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    print("%s: %s" % (name, json.dumps(result)))
    uncaught = [l for l in dom.stderr.splitlines() if "Uncaught" in l or
                ("CONSOLE" in l and "error" in l.lower())]
    if result["errors"] or uncaught:
        fail("%s: console errors: %s %s" % (name, result["errors"], uncaught))
    if result["steps"] != expected_steps:
        fail("%s: the page has %d steps, the trace %d" % (name, result["steps"], expected_steps))
    if result["steps_done"] != expected_steps or not result["at_last_frame"]:
        fail("%s: the step control reached %d of %d primitives (last frame: %s)" %
             (name, result["steps_done"], expected_steps, result["at_last_frame"]))
    if result["objects_compared"] == 0 or result["max_position_error"] > 1e-6:
        fail("%s: final object positions differ from the trace's by up to %g m (%d compared)" %
             (name, result["max_position_error"], result["objects_compared"]))
    # Measured, not asserted: the software renderer's frames per second.
    print("%s: render_fps %.1f on %s (software WebGL), %d frames" %
          (name, result["render_fps"] or 0, result["webgl"], result["frames"]))

    shot = os.path.join(work, name + ".png")
    if os.path.exists(shot):
        os.remove(shot)
    chromium(binary, ["--screenshot=" + shot, url])
    if not os.path.exists(shot):
        fail(name + ": chromium wrote no screenshot")
    colours, differing = canvas_statistics(shot)
    print("%s: screenshot %d colours, %.1f %% of the canvas unlike the background" %
          (name, colours, 100 * differing))
    if colours < 8 or differing < 0.02:
        fail("%s: the canvas looks blank (%d colours, %.2f %% non-background)" %
             (name, colours, 100 * differing))


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    tamp, work = sys.argv[1], sys.argv[2]
    binary = chromium_binary()
    if not binary:
        message = ("no chromium on the PATH (Debian package chromium; scripts/install_deps.sh "
                   "installs it)")
        if os.environ.get("CI") == "true":  # CI installs it: missing there is a failure
            fail(message)
        print("SKIPPED: " + message)
        return SKIP
    os.makedirs(work, exist_ok=True)
    check_page(binary, tamp, work, "geometric4",
               ["--domain", "clutter", "--world", "geometric", "--objects", "4", "--seed", "1"])
    check_page(binary, tamp, work, "symbolic64-pddl",
               ["--domain", "clutter", "--world", "symbolic", "--objects", "64", "--seed", "1",
                "--planner", "lama"])
    check_page(binary, tamp, work, "symbolic64",
               ["--domain", "clutter", "--world", "symbolic", "--objects", "64", "--seed", "1"])
    # 64 objects and the robot, for the frame rate at the largest geometric size (the run stops
    # after its first graph: a full 64-object geometric run plans motions for many minutes).
    check_page(binary, tamp, work, "geometric64",
               ["--domain", "clutter", "--world", "geometric", "--objects", "64", "--seed", "1",
                "--depth-limit", "1"])
    # The other domains' traces: Hanoi's PR2 scene, multi_clutter's two robots.
    check_page(binary, tamp, work, "hanoi4", ["--domain", "hanoi", "--disks", "4"])
    check_page(binary, tamp, work, "multi_clutter24",
               ["--domain", "multi_clutter", "--world", "symbolic", "--objects", "24",
                "--targets", "2"])
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
