"""The exshade Processing provider: its algorithms and its one setting,
the path of the exshade program (as Whitebox for Processing has)."""

import os

from qgis.PyQt.QtGui import QIcon
from qgis.core import QgsProcessingProvider

from .colour2d import ColourShadeAlgorithm
from .executable import SETTING
from .layered import LayeredAlgorithm
from .openness import OpennessAlgorithm
from .shade import ShadeAlgorithm
from .slope import SlopeAlgorithm
from .svf import SkyViewAlgorithm
from .texture import TextureAlgorithm
from .tiles import TilePyramidAlgorithm
from .tint import TintAlgorithm

HERE = os.path.dirname(__file__)


class ExshadeProvider(QgsProcessingProvider):
    def id(self):
        return 'exshade'

    def name(self):
        return 'exshade'

    def longName(self):  # noqa: N802
        return 'exshade (exaggerated shaded relief)'

    def icon(self):
        return QIcon(os.path.join(HERE, 'icon.svg'))

    def svgIconPath(self):  # noqa: N802
        return os.path.join(HERE, 'icon.svg')

    def load(self):
        try:
            from processing.core.ProcessingConfig import ProcessingConfig, Setting
        except ImportError:    # no Processing plugin: PATH is used
            self.refreshAlgorithms()
            return True
        ProcessingConfig.settingIcons[self.name()] = self.icon()
        ProcessingConfig.addSetting(Setting(
            self.name(), SETTING,
            'exshade executable (empty: found on PATH)', '',
            valuetype=Setting.FILE))
        ProcessingConfig.readSettings()
        self.refreshAlgorithms()
        return True

    def unload(self):
        try:
            from processing.core.ProcessingConfig import ProcessingConfig
            ProcessingConfig.removeSetting(SETTING)
        except ImportError:
            pass

    def loadAlgorithms(self):  # noqa: N802
        for alg in (ShadeAlgorithm(), ColourShadeAlgorithm(), TintAlgorithm(),
                    SkyViewAlgorithm(), OpennessAlgorithm(), SlopeAlgorithm(),
                    LayeredAlgorithm(), TextureAlgorithm(),
                    TilePyramidAlgorithm()):
            self.addAlgorithm(alg)

    def supportedOutputRasterLayerExtensions(self):  # noqa: N802
        return ['tif', 'png', 'exr']

    def defaultRasterFileExtension(self):  # noqa: N802
        return 'tif'
