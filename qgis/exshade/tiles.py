"""Tile pyramid (exshade:tiles): the tiles of a web map in one MBTiles
file (exshade --tiles), every zoom rendered from the DEM averaged onto
its grid.  With only INPUT and OUTPUT it writes what
`exshade --tiles INPUT OUTPUT.mbtiles` writes."""

import os

from qgis.core import (
    QgsProcessingException,
    QgsProcessingParameterFileDestination,
)

from . import options as opts
from .algorithm import ExshadeAlgorithm

# The shading options that a pyramid takes (attention is for one raster).
SHADING = [k for k in opts.SHADING if k not in ('FOCUS', 'FOCUS_RADIUS')]


class TilePyramidAlgorithm(ExshadeAlgorithm):
    NAME = 'tiles'
    DISPLAY_NAME = 'Tile pyramid'
    SUMMARY = ('The tiles of a web map, in Web Mercator, as one MBTiles '
               'file that QGIS, GDAL and web maps read: every zoom rendered '
               'from the DEM averaged onto that zoom\'s pixels, with the '
               'shading options given and the z factor times the zoom '
               'exaggeration per zoom below the DEM\'s native zoom; no '
               'seams between tiles, no tile for empty ground. See Web map '
               'tiles in exshade(1).')
    OPTION_KEYS = opts.TILES + SHADING + ['COLORMAP', 'GAMMA', 'TINT', 'BLEND',
                                          'EXTRA']

    def tags(self):
        return self.tr('tiles,mbtiles,xyz,web map,pyramid,hillshade,relief,'
                       'exaggerated,dem,terrain').split(',')

    def initAlgorithm(self, config=None):  # noqa: N802
        super().initAlgorithm(config)
        self.removeParameter(self.OUTPUT)
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT, self.tr('Output MBTiles file (tile pyramid)'),
            fileFilter=self.tr('MBTiles files (*.mbtiles)')))

    def arguments(self, parameters, context):
        layer = self.input_layer(parameters, context)
        output = self.parameterAsFileOutput(parameters, self.OUTPUT, context)
        if os.path.splitext(output)[1].lower() != '.mbtiles':
            raise QgsProcessingException(
                '{}: the tile pyramid is an MBTiles file; name it '
                'NAME.mbtiles'.format(output))
        args, extra = self.option_arguments(parameters, context, layer)
        return ['--tiles'] + args + extra + [layer.source(), output], output
