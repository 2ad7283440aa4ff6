#!/usr/bin/python3
"""cancel.py SRCDIR DEM WORKDIR: the plugin in a standalone QGIS
(QgsApplication([], False), the Processing framework, the plugin imported
and its provider registered), two runs of exshade:shade on DEM, a large
synthetic raster:

- one cancelled through QgsProcessingFeedback.cancel() once the progress
  bar passes 10 %: the exshade process it started has ended when the
  algorithm returns, and neither OUTPUT nor a temporary is left;
- one run to the end: the progress rises to 100 and the result loads as a
  valid raster layer of the DEM's size.

Prints "ok - " / "FAIL - " lines; exit 1 on a failure."""

import os
import sys
import time

srcdir, dem, work = sys.argv[1:4]
sys.path.insert(0, '/usr/share/qgis/python/plugins')     # Processing
sys.path.insert(0, os.path.join(srcdir, 'qgis'))           # the plugin

from qgis.core import (QgsApplication, QgsProcessingContext,  # noqa: E402
                       QgsProcessingFeedback, QgsRasterLayer)

QgsApplication.setPrefixPath('/usr', True)
app = QgsApplication([], False)
app.initQgis()
from processing.core.Processing import Processing  # noqa: E402
Processing.initialize()
import processing  # noqa: E402
import exshade  # noqa: E402

plugin = exshade.classFactory(None)
plugin.initProcessing()

fails = 0


def report(good, text):
    global fails
    print(('ok - ' if good else 'FAIL - ') + text)
    sys.stdout.flush()
    fails += not good


def processes_writing(path):
    """PIDs of the live processes whose command line names PATH."""
    pids = []
    for pid in os.listdir('/proc'):
        if not pid.isdigit():
            continue
        try:
            with open('/proc/{}/cmdline'.format(pid), 'rb') as f:
                args = f.read().split(b'\0')
            with open('/proc/{}/stat'.format(pid)) as f:
                state = f.read().rsplit(')', 1)[1].split()[0]
        except OSError:
            continue
        if path.encode() in args and state != 'Z':
            pids.append(int(pid))
    return pids


report(QgsApplication.processingRegistry().providerById('exshade') is not None,
       'the provider is registered (id exshade)')

# -- cancelled -------------------------------------------------------------
out = os.path.join(work, 'cancelled.tif')
feedback = QgsProcessingFeedback()
seen = {'progress': [], 'pids': [], 'at': None}


def on_progress(p):
    seen['progress'].append(p)
    if p >= 10 and not feedback.isCanceled():
        seen['pids'] = processes_writing(out)
        seen['at'] = time.monotonic()
        feedback.cancel()


feedback.progressChanged.connect(on_progress)
params = {'INPUT': dem, 'OUTPUT': out, 'SMOOTH': 'exact', 'EXTRA': '-j 1'}
start = time.monotonic()
result = processing.run('exshade:shade', params, context=QgsProcessingContext(),
                        feedback=feedback)
end = time.monotonic()
report(seen['at'] is not None and seen['progress'][-1] < 100,
       'cancelled mid-run (progress reached {}%)'.format(seen['progress'][-1] if seen['progress'] else None))
report(len(seen['pids']) == 1,
       'one exshade process was running at the cancel (pids {})'.format(seen['pids']))
alive = [p for p in seen['pids'] if os.path.exists('/proc/{}'.format(p)) and processes_writing(out)]
report(not alive, 'the exshade process has ended when the algorithm returns ({:.2f} s after the cancel, '
       'run {:.2f} s in all)'.format(end - (seen['at'] or end), end - start))
report(not os.path.exists(out), 'no OUTPUT after the cancel')
left = [n for n in os.listdir(work) if n.startswith('.exshade-')]
report(not left, 'no temporary left beside OUTPUT ({})'.format(left))
report('OUTPUT' not in result, 'the cancelled run returns no output layer ({})'.format(result))

# -- to the end ------------------------------------------------------------
out = os.path.join(work, 'whole.tif')
feedback = QgsProcessingFeedback()
progress = []
feedback.progressChanged.connect(progress.append)
result = processing.run('exshade:shade', {'INPUT': dem, 'OUTPUT': out},
                        context=QgsProcessingContext(), feedback=feedback)
report(progress and progress[-1] == 100 and progress == sorted(progress) and len(progress) > 10,
       'progress rises to 100 in steps ({} updates)'.format(len(progress)))
layer = QgsRasterLayer(result.get('OUTPUT', ''), 'relief')
src = QgsRasterLayer(dem, 'dem')
report(layer.isValid() and layer.width() == src.width() and layer.height() == src.height(),
       'the result loads as a raster layer ({} x {})'.format(layer.width(), layer.height()))

plugin.unload()
print('{} failed'.format(fails))
sys.stdout.flush()
# Not app.exitQgis(): PyQGIS 3.22 may crash tearing down a standalone
# application after Processing.initialize(); nothing is left to save.
os._exit(1 if fails else 0)
