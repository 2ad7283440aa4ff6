#!/usr/bin/python3
"""runner_test SRCDIR: the plugin's runner (qgis/exshade/runner.py, plain
Python) without QGIS: exshade's stderr cut into chunks anywhere gives the
same progress and messages; a failing program's messages are the error; a
cancel ends the program by SIGTERM, or by SIGKILL when it ignores that,
and leaves no temporary.  Prints "ok - " / "FAIL - " lines."""

import os
import random
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(sys.argv[1], 'qgis'))
from exshade import runner  # noqa: E402

fails = 0


def report(good, text):
    global fails
    print(('ok - ' if good else 'FAIL - ') + text)
    fails += not good


STREAM = ('0...10...20...exshade: warning: GDAL: a warning mid-line\n'
          '30...40...50...60...70...80...90...100 - done.\n'
          'exshade: out.tif: cannot write: No space left on device\n')
rng = random.Random(14)
good = True
for trial in range(300):
    progress, messages = [], []
    reader = runner.StderrReader(progress.append, messages.append)
    i = 0
    while i < len(STREAM):
        k = rng.randint(1, 9)
        reader.feed(STREAM[i:i + k])
        i += k
    reader.flush()
    good &= messages == ['warning: GDAL: a warning mid-line',
                         'out.tif: cannot write: No space left on device']
    good &= progress == [t * 2.5 for t in range(41)]
report(good, 'progress 0, 2.5 .. 100 and both messages, stderr cut anywhere (300 cuts)')


class Feedback:
    def __init__(self, cancel_at=None):
        self.progress, self.warnings, self.console = [], [], []
        self.cancel_at, self.cancelled = cancel_at, False

    def isCanceled(self):  # noqa: N802
        return self.cancelled

    def setProgress(self, p):  # noqa: N802
        self.progress.append(p)
        if self.cancel_at is not None and p >= self.cancel_at:
            self.cancelled = True

    def pushWarning(self, text):  # noqa: N802
        self.warnings.append(text)

    def pushConsoleInfo(self, text):  # noqa: N802
        self.console.append(text)

    def pushInfo(self, text):  # noqa: N802
        pass


fb = Feedback()
try:
    runner.run(['sh', '-c', 'printf "0...10" >&2; echo "exshade: -alt: 100 is out of range (0 to 90)" >&2; exit 2'], fb)
    report(False, 'a failing run raises Failed')
except runner.Failed as e:
    report(str(e) == 'exshade: -alt: 100 is out of range (0 to 90)',
           'a failing run raises Failed with exshade\'s message ({})'.format(e))

fb = Feedback()
warnings = runner.run(['sh', '-c', 'echo "exshade: warning: w" >&2; printf "0...10...20...30...40...50...60...70...80...90...100 - done.\\n" >&2'], fb)
report(warnings == ['warning: w'] and fb.warnings == ['exshade: warning: w'] and fb.progress[-1] == 100,
       'a run that succeeds: warnings pushed as warnings, progress to 100')

work = tempfile.mkdtemp()
out = os.path.join(work, 'out.tif')
for name, trap, grace in (('SIGTERM', 'trap "rm -f {t}; exit 143" TERM', 10.0),
                          ('SIGKILL (SIGTERM ignored)', 'trap "" TERM', 0.5)):
    temp = os.path.join(work, '.exshade-out.tif.XXXX')
    script = ('touch {t}; ' + trap + '; printf 0 >&2; '
              'while :; do printf . >&2; sleep 0.05; done').format(t=temp)
    fb = Feedback(cancel_at=5)
    start = time.monotonic()
    try:
        runner.run(['sh', '-c', script], fb, output=out, grace=grace)
        report(False, 'cancel by {}: raises Cancelled'.format(name))
    except runner.Cancelled:
        report(not os.listdir(work),
               'cancel by {}: Cancelled after {:.2f} s, nothing left in the folder ({})'.format(
                   name, time.monotonic() - start, os.listdir(work)))
print('{} failed'.format(fails))
sys.exit(1 if fails else 0)
