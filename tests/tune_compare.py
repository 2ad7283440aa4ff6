# tune_compare.py - what --tune pages show against exshade's renders
# (for tests/cli_tune.sh): open each PAGE#FRAGMENT&result in headless
# Chromium, decode the PNG data URL the page writes into #result, and
# compare it, on the valid pixels of DEM (in window X Y W H), with the
# raster RENDER that the CLI made with the same settings.
#
#   python3 tune_compare.py [--direct] LIST
#
# LIST has one comparison a line, tab-separated: PAGE, FRAGMENT (may be
# empty), RENDER, DEM, and "X Y W H" or nothing.  Each gets one output
# line, "ok - ..." or "FAIL - ...": pixels, exact, within 1, largest
# difference, and what the page said in its messages.  A comparison holds
# when within 1 Byte level on at least 99 % of the valid pixels and never
# more than 3 off, with 0 in every band at nodata.  Exit 0 when all hold.
#
# The pages are opened one after the other in frames of one harness page
# in one browser (--allow-file-access-from-files lets it read them), as
# starting a browser per page would take most of the time; --direct
# opens each page by itself with --dump-dom instead, as a user's browser
# would open it.  CHROMIUM names the browser (default chromium).
import base64
import json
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
         "--virtual-time-budget=600000"]

HARNESS = """<!doctype html><html><body><pre id="all"></pre><script>
const urls = %s, out = [];
let i = 0, frame = null, waited = 0;
function next() {
  if (i === urls.length) {
    document.getElementById('all').textContent = JSON.stringify(out);
    return;
  }
  if (frame) frame.remove();
  frame = document.createElement('iframe');
  frame.width = 64; frame.height = 64;
  frame.src = urls[i];
  document.body.append(frame);
  waited = 0;
  setTimeout(poll, 50);
}
function poll() {
  let r = null, m = '';
  try {
    const d = frame.contentDocument;
    r = d && d.getElementById('result');
    m = d && d.getElementById('messages') ? d.getElementById('messages').textContent : '';
  } catch (e) { m = String(e); }
  if ((r && r.textContent) || ++waited > 24000) {
    out.push({ result: r ? r.textContent : '', messages: m });
    i++;
    next();
  } else {
    setTimeout(poll, 50);
  }
}
next();
</script></body></html>
"""


def chromium(url, extra=()):
    """The DOM of URL once it has run, from headless Chromium."""
    profile = tempfile.mkdtemp(prefix="exshade-chromium.")
    try:
        cmd = [os.environ.get("CHROMIUM", "chromium")] + FLAGS + \
            list(extra) + ["--user-data-dir=" + profile, "--dump-dom", url]
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=1800)
        return r.stdout.decode("utf-8", "replace")
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def text_of(dom, ident):
    # the messages are divs in a div, before the next heading
    end = r"</div>\s*<h2" if ident == "messages" else r"</(?:div|pre)>"
    m = re.search(r'id="%s"[^>]*>(.*?)%s' % (ident, end), dom, re.S)
    if not m:
        return ""
    t = re.sub(r"</div>", " | ", m.group(1))
    t = re.sub(r"<[^>]*>", "", t).strip(" |")
    return (t.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", '"')
            .replace("&#39;", "'").replace("&amp;", "&"))


def url_of(page, fragment):
    return "file://" + os.path.abspath(page) + "#" + fragment + "&result"


def pictures(items, direct):
    """[(data URL or error text, messages)] for each (page, fragment)."""
    if direct:
        out = []
        for page, frag in items:
            dom = chromium(url_of(page, frag))
            out.append((text_of(dom, "result"), text_of(dom, "messages")))
        return out
    tmp = tempfile.mkdtemp(prefix="exshade-harness.")
    try:
        harness = os.path.join(tmp, "harness.html")
        with open(harness, "w") as f:
            f.write(HARNESS % json.dumps([url_of(p, g) for p, g in items])
                    .replace("<", "\\u003c"))
        dom = chromium("file://" + harness, ["--allow-file-access-from-files"])
        found = json.loads(text_of(dom, "all") or "[]")
        found += [{"result": "no answer from the harness", "messages": ""}] * \
            (len(items) - len(found))
        return [(r["result"], r["messages"]) for r in found]
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def decode(url):
    png = "/vsimem/tune_compare.png"
    gdal.FileFromMemBuffer(png, base64.b64decode(url.split(",", 1)[1]))
    ds = gdal.Open(png)
    a = ds.ReadAsArray().astype(np.int32)
    ds = None
    gdal.Unlink(png)
    return a if a.ndim == 3 else a[None]


def compare(url, msgs, render, dem, win):
    """(holds, what was found)"""
    said = "; page says: " + msgs if msgs else ""
    if not url.startswith("data:image/png;base64,"):
        return False, "no picture from the page: " + (url or "nothing") + said
    got = decode(url)
    ds = gdal.Open(render)
    want = ds.ReadAsArray().astype(np.int32)
    want = want if want.ndim == 3 else want[None]
    d = gdal.Open(dem)
    band = d.GetRasterBand(1)
    z = (band.ReadAsArray(*win) if win else band.ReadAsArray()).astype(np.float64)
    nd = band.GetNoDataValue()
    valid = np.isfinite(z)
    if nd is not None:
        valid &= z != nd
    if got.shape != want.shape:
        return False, "page %s, render %s: not the same size" % (got.shape, want.shape)
    diff = np.abs(got - want).max(axis=0)[valid]
    n = diff.size
    exact = (diff == 0).mean() * 100 if n else 0
    within = (diff <= 1).mean() * 100 if n else 0
    worst = int(diff.max()) if n else 0
    holes = int((got[:, ~valid] != 0).sum())
    text = "%d valid pixels: %.2f %% exact, %.3f %% within 1, at most %d off%s%s" % (
        n, exact, within, worst,
        ", %d nodata values not 0" % holes if holes else "", said)
    return n > 0 and within >= 99 and worst <= 3 and holes == 0, text


def main(argv):
    direct = "--direct" in argv
    args = [a for a in argv[1:] if a != "--direct"]
    rows = []
    with open(args[0]) as f:
        for line in f:
            line = line.rstrip("\n")
            if line:
                rows.append((line.split("\t") + [""] * 5)[:5])
    found = pictures([(r[0], r[1]) for r in rows], direct)
    status = 0
    for (page, frag, render, dem, win), (url, msgs) in zip(rows, found):
        w = [int(v) for v in win.split()] if win.strip() else None
        holds, text = compare(url, msgs, render, dem, w)
        print("%s - %s #%s: %s" % ("ok" if holds else "FAIL",
                                    os.path.basename(page), frag, text))
        status |= 0 if holds else 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
