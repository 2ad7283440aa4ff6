"""Sky-view factor (exshade:svf): -m svf, RVT's sky-view factor, Float32
by default (the quantity, 0..1)."""

from . import options as opts
from .algorithm import ExshadeAlgorithm


class SkyViewAlgorithm(ExshadeAlgorithm):
    NAME = 'svf'
    DISPLAY_NAME = 'Sky-view factor'
    SUMMARY = ('The share of the sky seen from each cell within the search '
               'radius (0..1), as RVT computes it: the horizon\'s elevation in '
               'each of the directions, round on the ground (no scale is '
               'needed for a DEM in degrees). Float32 writes the sky-view '
               'factor itself, Byte and UInt16 its stretch (0.6375..1 by '
               'default). See Sky-view factor and openness in exshade(1).')
    FIXED = ['-m', 'svf']
    OPTION_KEYS = opts.SEARCH + ['STRETCH', 'AERIAL'] + opts.GEOMETRY + opts.OUTPUT
    OVERRIDES = {'OUTPUT_TYPE': {'default': 'Float32'}}
