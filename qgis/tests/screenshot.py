#!/usr/bin/python3
"""screenshot.py SRCDIR DEM PNG: the Exaggerated shading dialog, as the
Processing toolbox opens it, grabbed to PNG (for the README's picture,
doc/qgis-dialog.png).  Runs offscreen (QT_QPA_PLATFORM=offscreen) or
under Xvfb:

    QT_QPA_PLATFORM=offscreen qgis/tests/screenshot.py . dem.tif doc/qgis-dialog.png
    xvfb-run -a qgis/tests/screenshot.py . dem.tif doc/qgis-dialog.png
"""

import os
import sys

srcdir, dem, png = sys.argv[1:4]
sys.path.insert(0, '/usr/share/qgis/python/plugins')
sys.path.insert(0, os.path.join(srcdir, 'qgis'))

from qgis.core import QgsApplication, QgsProject, QgsRasterLayer  # noqa: E402

QgsApplication.setPrefixPath('/usr', True)
app = QgsApplication([], True)
app.initQgis()

from unittest import mock  # noqa: E402
import qgis.utils  # noqa: E402
from qgis.gui import QgsMapCanvas, QgsMessageBar  # noqa: E402
from qgis.PyQt.QtWidgets import QMainWindow  # noqa: E402

# The dialog asks QGIS's interface for a map canvas and a main window: a
# stand-in with real ones (qgis.testing.mocked needs python3-mock).
window, canvas, bar = QMainWindow(), QgsMapCanvas(), QgsMessageBar()
iface = mock.MagicMock()
iface.mainWindow.return_value = window
iface.mapCanvas.return_value = canvas
iface.messageBar.return_value = bar
iface.browserModel.return_value = None
iface.activeLayer.return_value = None
qgis.utils.iface = iface

from processing.core.Processing import Processing  # noqa: E402
Processing.initialize()
import exshade  # noqa: E402
from qgis.PyQt.QtCore import QTimer  # noqa: E402
from processing.gui.AlgorithmDialog import AlgorithmDialog  # noqa: E402

plugin = exshade.classFactory(iface)
plugin.initProcessing()

layer = QgsRasterLayer(dem, os.path.splitext(os.path.basename(dem))[0])
QgsProject.instance().addMapLayer(layer)
alg = QgsApplication.processingRegistry().createAlgorithmById('exshade:shade')
dialog = AlgorithmDialog(alg, False, None)
dialog.resize(900, 1010)
dialog.show()


def grab():
    dialog.grab().save(png)
    print('wrote', png)
    sys.stdout.flush()
    os._exit(0)


QTimer.singleShot(1500, grab)
app.exec_()
