"""Tinted relief (exshade:tint): a hypsometric tint, by height, blended
with the shading (--tint, --blend)."""

from . import options as opts
from .algorithm import ExshadeAlgorithm


class TintAlgorithm(ExshadeAlgorithm):
    NAME = 'tint'
    DISPLAY_NAME = 'Tinted relief'
    SUMMARY = ('Blends a hypsometric tint (a gdaldem color-relief file of '
               'heights: "height R G B" lines, or "nv R G B" for nodata) '
               'with the shading, by multiplying or in soft light. See '
               'Colour, two lights and tints in exshade(1).')
    OPTION_KEYS = ['TINT', 'BLEND'] + opts.SHADING + opts.OUTPUT
    OVERRIDES = {'TINT': {'optional': False}}
