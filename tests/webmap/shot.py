# shot.py - a screenshot of a web page once the page says it is ready,
# from headless Chromium driven through the DevTools protocol on a pipe
# (--remote-debugging-pipe: JSON messages ended by a NUL byte, commands
# on the browser's fd 3, answers and events on its fd 4; no port, no
# websocket library).
#
#   python3 shot.py URL WIDTH HEIGHT OUT.png [READY]
#
# READY is a JavaScript expression (default `window.webmapDone`) polled
# every 50 ms until it is neither null nor undefined; its value, as JSON,
# is printed on stdout, and the viewport (WIDTH x HEIGHT CSS pixels, one
# device pixel each) is then written to OUT.png.  Exit 1 with a message
# on stderr when the page does not get ready within WEBMAP_TIMEOUT
# seconds (default 60) or the browser fails.  CHROMIUM names the browser
# (default chromium).
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--force-device-scale-factor=1",
         "--force-color-profile=srgb", "--remote-debugging-pipe"]


class Browser:
    """One headless Chromium and the pipe to its DevTools endpoint."""

    def __init__(self, width, height):
        self.profile = tempfile.mkdtemp(prefix="webmap-chromium.")
        to_r, self.to_w = os.pipe()        # we write, Chromium reads fd 3
        self.from_r, from_w = os.pipe()    # Chromium writes fd 4, we read
        cmd = [os.environ.get("CHROMIUM", "chromium")] + FLAGS + [
            "--user-data-dir=" + self.profile,
            "--window-size=%d,%d" % (width, height), "about:blank"]

        def fds():
            os.dup2(to_r, 3)
            os.dup2(from_w, 4)
        self.proc = subprocess.Popen(cmd, preexec_fn=fds, pass_fds=(3, 4),
                                     stdin=subprocess.DEVNULL,
                                     stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        os.close(to_r)
        os.close(from_w)
        self.buf = b""
        self.next_id = 0

    def send(self, method, params=None, session=None):
        """The result of one command (raises on a protocol error)."""
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.to_w, json.dumps(msg).encode() + b"\0")
        while True:
            reply = self.receive()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError("%s: %s" % (method, reply["error"]))
                return reply.get("result", {})

    def receive(self):
        while b"\0" not in self.buf:
            chunk = os.read(self.from_r, 1 << 16)
            if not chunk:
                raise RuntimeError("the browser closed its pipe")
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def close(self):
        try:
            os.write(self.to_w, json.dumps(
                {"id": 0, "method": "Browser.close", "params": {}}).encode() + b"\0")
        except OSError:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self.to_w)
        os.close(self.from_r)
        shutil.rmtree(self.profile, ignore_errors=True)


def shot(url, width, height, out, ready, timeout):
    b = Browser(width, height)
    try:
        target = b.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        s = b.send("Target.attachToTarget",
                   {"targetId": target, "flatten": True})["sessionId"]
        b.send("Emulation.setDeviceMetricsOverride",
               {"width": width, "height": height, "deviceScaleFactor": 1,
                "mobile": False}, s)
        b.send("Page.enable", session=s)
        b.send("Page.navigate", {"url": url}, s)
        end = time.time() + timeout
        value = None
        while value is None:
            if time.time() > end:
                raise RuntimeError("the page was not ready (%s) within %g s"
                                   % (ready, timeout))
            time.sleep(0.05)
            r = b.send("Runtime.evaluate", {
                "expression": "JSON.stringify((%s) ?? null)" % ready,
                "returnByValue": True}, s)
            value = json.loads(r.get("result", {}).get("value") or "null")
        # two animation frames: what the page last changed is painted
        b.send("Runtime.evaluate", {
            "expression": "new Promise(r => requestAnimationFrame(() => "
                          "requestAnimationFrame(() => r(1))))",
            "awaitPromise": True}, s)
        png = b.send("Page.captureScreenshot", {"format": "png"}, s)["data"]
        with open(out, "wb") as f:
            f.write(base64.b64decode(png))
        return value
    finally:
        b.close()


def main(argv):
    if len(argv) not in (5, 6):
        sys.stderr.write("usage: shot.py URL WIDTH HEIGHT OUT.png [READY]\n")
        return 2
    ready = argv[5] if len(argv) == 6 else "window.webmapDone"
    try:
        value = shot(argv[1], int(argv[2]), int(argv[3]), argv[4], ready,
                     float(os.environ.get("WEBMAP_TIMEOUT", "60")))
    except (RuntimeError, OSError) as e:
        sys.stderr.write("shot.py: %s\n" % e)
        return 1
    print(json.dumps(value))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
