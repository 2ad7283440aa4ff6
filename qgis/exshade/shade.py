"""Exaggerated shading (exshade:shade): every shading option of exshade.
With only INPUT and OUTPUT it writes what `exshade INPUT OUTPUT` writes."""

from . import options as opts
from .algorithm import ExshadeAlgorithm


class ShadeAlgorithm(ExshadeAlgorithm):
    NAME = 'shade'
    DISPLAY_NAME = 'Exaggerated shading'
    SUMMARY = ('Shaded relief with exaggerated shading (Rusinkiewicz, Burns '
               'and DeCarlo, 2006): soft-toon shading computed at many '
               'scales, with the light kept grazing everywhere, as in '
               'hand-drawn relief maps; or one of exshade\'s other methods. '
               'The spacing of geographic rasters is measured on the '
               'ellipsoid: no scale is needed for a DEM in degrees.')
    OPTION_KEYS = opts.SHADING + ['COLORMAP', 'GAMMA'] + opts.OUTPUT
