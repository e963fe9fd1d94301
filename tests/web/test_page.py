"""The page of `hyperslice share` in Debian's Chromium, headless, offline, driven over the
DevTools protocol (tests/web/cdp.py): its own sections against the engine's, the link, the
picture against `hyperslice render`, a non-orientable complex's folded colour bar, a damaged page.

usage: test_page.py HYPERSLICE WORKDIR   (exit 0: all held; 77: no chromium, skipped)
HS_TEST_SEED sets the meshes' seed (default 1)."""
import json
import os
import sys
import zlib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import cdp  # noqa: E402
from checks import check, run, status  # noqa: E402

CHROMIUM = "/usr/bin/chromium"


def read_png(data):
    """RGB of an 8-bit, non-interlaced PNG (what Chromium and hyperslice render write)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    at, idat, w = 8, b"", None
    while at < len(data):
        n = int.from_bytes(data[at:at + 4], "big")
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, interlace = (int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big"),
                                              body[8], body[9], body[12])
            assert depth == 8 and interlace == 0 and colour in (2, 6), (depth, colour, interlace)
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        at += 12 + n
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(h, 1 + w * channels)
    out = np.zeros((h, w * channels), dtype=np.int32)
    prev = np.zeros(w * channels, dtype=np.int32)
    for y in range(h):
        f, line = raw[y, 0], raw[y, 1:].astype(np.int32)
        cur = np.zeros_like(line)
        if f == 0:
            cur = line
        elif f == 2:
            cur = (line + prev) & 255
        else:
            for x in range(len(line)):
                a = cur[x - channels] if x >= channels else 0
                b, c = prev[x], prev[x - channels] if x >= channels else 0
                if f == 1:
                    p = a
                elif f == 3:
                    p = (a + b) // 2
                else:
                    pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                    p = a if pa <= pb and pa <= pc else b if pb <= pc else c
                cur[x] = (line[x] + p) & 255
        out[y], prev = cur, cur
    return out.reshape(h, w, channels)[:, :, :3]


def main(hs, work):
    if not os.access(CHROMIUM, os.X_OK):
        print("skipped: no chromium (Debian: chromium)")
        return 77
    os.makedirs(work, exist_ok=True)
    seed = os.environ.get("HS_TEST_SEED", "1")
    torus, klein = os.path.join(work, "torus3.hsc"), os.path.join(work, "klein3.hsc")
    run(hs, "mesh", "--sites", "6500", "--seed", seed, "-q", "-o", torus)  # the paper's size
    run(hs, "mesh", "--model", "klein3", "--sites", "2000", "--seed", seed, "-q", "-o", klein)
    page = os.path.join(work, "torus3.html")
    made = json.loads(run(hs, "share", torus, "-o", page, "--json"))
    size = os.path.getsize(page)
    check(size == made["page_bytes"] and size <= 5 * 2**20, "the paper-size page is %.2f MB (<= 5)" % (size / 2**20))

    b = cdp.Browser(width=960, height=720)
    try:
        b.open("file://" + page)
        check(not b.exceptions, "the page's scripts run without an uncaught exception %s" % [
            e["params"]["exceptionDetails"].get("exception", {}).get("description", "") for e in b.exceptions])
        first = b.eval("hsPage.ready.then(s => s)")
        check(first["triangles"] > 0 and b.eval("hsPage.error") is None, "the page loads and shows a section")
        print("      first picture %.0f ms after navigation" % b.eval("hsPage.first_picture_ms"))

        # Plates 1-8: the page's sections are the engine's (counts exactly).
        plates = [json.loads(line) for line in run(hs, "slice", torus, "--sweep", "0.1:6.6:8", "--backend", "serial",
                                                    "--json").splitlines()]
        for p in plates:
            s = b.eval("hsPage.setOffset(%r)" % p["offset"])
            same = all(s[k] == p[k] for k in ("triangles", "vertices", "active_tets", "euler", "components"))
            check(same, "plate at w0 = %.4f: %d triangles, Euler %d, %d components (engine: %d, %d, %d)" % (
                p["offset"], s["triangles"], s["euler"], s["components"], p["triangles"], p["euler"], p["components"]))
        check(len({p["euler"] for p in plates}) > 1, "moving the offset changes the section")

        # A turned normal: the page's hyperplane is the one the command makes from the same numbers.
        s = b.eval("hsPage.setNormal(20, -10, 5)")
        n = ",".join(repr(x) for x in s["normal"])
        e = json.loads(run(hs, "slice", torus, "--normal", n, "--offset", repr(s["offset"]), "--backend", "serial",
                           "--json"))
        check(all(s[k] == e[k] for k in ("triangles", "vertices", "euler", "components")),
              "an oblique hyperplane (%s): %d triangles, engine %d" % (n, s["triangles"], e["triangles"]))

        # The link restores the view.
        b.eval("hsPage.setOffset(1.7)")
        b.eval("hsPage.restore('#o=1.7&n=10,0,-5&cam=-60,20,35')")
        want = b.eval("hsPage.state()")
        link = b.eval("hsPage.link()")
        b.open("about:blank")
        b.open(link)
        b.eval("hsPage.ready")
        got = b.eval("hsPage.state()")
        check(all(abs(got[k] - want[k]) < 1e-9 for k in ("offset", "ax", "ay", "az", "azimuth", "elevation", "distance")),
              "the link %s restores the view" % link.split("#")[1])

        # The picture: `hyperslice render` of the same view, on the surface's pixels.
        b.open("file://" + page)
        b.eval("hsPage.ready")
        b.eval("hsPage.restore('#o=2.9&n=0,0,0&cam=-35,30,0')")
        b.eval("hsPage.showPanel(false)")
        b.eval("hsPage.frameSection()")
        shot = read_png(b.screenshot())
        picture = os.path.join(work, "render.png")
        run(hs, "render", torus, "--offset", "2.9", "--size", "960x720", "--no-colour-bar", "--backend", "serial",
            "-q", "-o", picture)
        ref = read_png(open(picture, "rb").read())
        rows = slice(0, 640)  # the render's caption is below
        background = np.array([15, 15, 20])
        on_page = np.abs(shot[rows] - background).max(axis=2) > 24
        on_ref = np.abs(ref[rows] - background).max(axis=2) > 24
        both = on_page & on_ref
        overlap = both.sum() / max(1, (on_page | on_ref).sum())
        diff = np.abs(shot[rows][both] - ref[rows][both]).max(axis=1)
        med, p90 = (float(np.median(diff)), float(np.percentile(diff, 90))) if diff.size else (255.0, 255.0)
        check(on_ref.sum() > 20000 and overlap >= 0.98 and med <= 2 and p90 <= 8,
              "the page's picture is render's: %.1f %% of the surface's pixels on both, colour difference median "
              "%.0f, 90th percentile %.0f (tolerance 98 %%, 2, 8 of 255)" % (100 * overlap, med, p90))
        b.eval("hsPage.showPanel(true)")
        fps = b.eval("hsPage.measureFps(60)")
        print("      %.1f frames per second while the offset moves (a slice and a picture each)" % fps["fps"])

        # A non-orientable complex: the folded colour bar, and its sections are the engine's.
        kpage = os.path.join(work, "klein3.html")
        run(hs, "share", klein, "-o", kpage)
        b.open("file://" + kpage)
        s = b.eval("hsPage.ready.then(() => hsPage.setOffset(0.5))")
        e = json.loads(run(hs, "slice", klein, "--offset", "0.5", "--backend", "serial", "--crossings", "--json"))
        check(b.eval("hsPage.folded") is True and s["triangles"] == e["triangles"] and s["euler"] == e["euler"],
              "klein3's page folds its colour bar; its section at 0.5 is the engine's (%s)" % s["named"])
        x = e["self_intersection"]
        check(s["crossing_curves"] == x["curves"] > 0 and s["crossing_segments"] == x["segments"],
              "klein3's page draws where the section crosses itself: %d curves of %d segments (slice --crossings: "
              "%d, %d)" % (s["crossing_curves"], s["crossing_segments"], x["curves"], x["segments"]))

        # A damaged page shows an error, not a blank canvas.
        text = open(page).read()
        at = text.index('id="hs-payload"')
        at = text.index(">", at) + 5000
        bad = text[:at] + ("A" if text[at] != "A" else "B") + text[at + 1:]
        bpage = os.path.join(work, "damaged.html")
        open(bpage, "w").write(bad)
        b.open("file://" + bpage)
        err = b.eval("hsPage.ready.then(() => null, e => e.message)")
        shown = b.eval("!document.getElementById('error').hidden && document.getElementById('error').textContent")
        check(bool(err) and bool(shown) and "damaged" in shown, "a damaged page says so: %s" % shown)
    finally:
        b.close()
    return status()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
