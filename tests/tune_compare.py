# tune_compare.py - what a --tune page shows against exshade's render
# (for tests/cli_tune.sh): open PAGE#FRAGMENT&result in headless
# Chromium, decode the PNG data URL the page writes into #result, and
# compare it, on the valid pixels of DEM (its window), with the raster
# RENDER that the CLI made with the same settings.
#
#   python3 tune_compare.py PAGE FRAGMENT RENDER DEM [X Y W H]
#
# Prints one line: pixels, exact, within 1, largest difference; exits 0
# when within 1 Byte level on at least 99 % of the valid pixels and never
# more than 3 off, 1 otherwise, 2 when the page gave no picture.
# CHROMIUM names the browser (default chromium); CHROMIUM_FLAGS adds flags.
import base64
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from osgeo import gdal

gdal.UseExceptions()

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync",
         "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--virtual-time-budget=120000"]


def dump(url):
    """The page's DOM once it has run, from headless Chromium."""
    profile = tempfile.mkdtemp(prefix="exshade-chromium.")
    try:
        cmd = [os.environ.get("CHROMIUM", "chromium")] + FLAGS + \
            os.environ.get("CHROMIUM_FLAGS", "").split() + \
            ["--user-data-dir=" + profile, "--dump-dom", url]
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=300)
        return r.stdout.decode("utf-8", "replace")
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def element(dom, ident):
    m = re.search(r'id="%s"[^>]*>([^<]*)<' % ident, dom)
    return m.group(1) if m else ""


def page_picture(page, fragment):
    """The page's picture as an array (bands, rows, columns), or None,
    and the page's messages."""
    dom = dump("file://" + os.path.abspath(page) + "#" + fragment + "&result")
    url = element(dom, "result")
    msgs = re.sub(r"<[^>]*>", " ", re.search(r'id="messages"[^>]*>(.*?)</div>\s*<h2',
                                              dom, re.S).group(1)) if 'id="messages"' in dom else ""
    if not url.startswith("data:image/png;base64,"):
        return None, (url or "no #result") + " " + msgs.strip()
    png = "/vsimem/tune_compare.png"
    gdal.FileFromMemBuffer(png, base64.b64decode(url.split(",", 1)[1]))
    ds = gdal.Open(png)
    a = ds.ReadAsArray().astype(np.int32)
    ds = None
    gdal.Unlink(png)
    return (a if a.ndim == 3 else a[None]), msgs.strip()


def main(argv):
    page, fragment, render, dem = argv[1:5]
    win = [int(v) for v in argv[5:9]] if len(argv) > 5 else None
    got, msgs = page_picture(page, fragment)
    if got is None:
        print("no picture from the page: " + msgs)
        return 2
    ds = gdal.Open(render)
    want = ds.ReadAsArray().astype(np.int32)
    want = want if want.ndim == 3 else want[None]
    d = gdal.Open(dem)
    band = d.GetRasterBand(1)
    z = band.ReadAsArray(*win) if win else band.ReadAsArray()
    z = z.astype(np.float64)
    nd = band.GetNoDataValue()
    valid = np.isfinite(z)
    if nd is not None:
        valid &= z != nd
    if got.shape != want.shape:
        print("page %s, render %s: not the same size" % (got.shape, want.shape))
        return 1
    diff = np.abs(got - want).max(axis=0)[valid]
    n = diff.size
    exact = (diff == 0).mean() * 100
    within = (diff <= 1).mean() * 100
    worst = int(diff.max()) if n else 0
    # the page's nodata: 0 in every band
    holes = (got[:, ~valid] != 0).sum()
    print("%d valid pixels: %.2f %% exact, %.3f %% within 1, at most %d off%s%s"
          % (n, exact, within, worst,
             ", %d nodata pixels not 0" % holes if holes else "",
             "; page says: " + msgs if msgs else ""))
    return 0 if n > 0 and within >= 99 and worst <= 3 and holes == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
