"""Slope (exshade:slope): -m slope, gdaldem slope's degrees, Float32 by
default."""

from . import options as opts
from .algorithm import ExshadeAlgorithm


class SlopeAlgorithm(ExshadeAlgorithm):
    NAME = 'slope'
    DISPLAY_NAME = 'Slope'
    SUMMARY = ('The slope in degrees, as gdaldem slope -compute_edges computes '
               'it (Horn\'s or Zevenbergen and Thorne\'s gradient), with '
               'exshade\'s ground geometry: a DEM in degrees needs no scale. '
               'Float32 writes degrees, Byte and UInt16 the stretch (0..50 '
               'degrees, inverted: steep is dark).')
    FIXED = ['-m', 'slope']
    OPTION_KEYS = ['ALG', 'STRETCH'] + opts.GEOMETRY + opts.OUTPUT
    OVERRIDES = {'OUTPUT_TYPE': {'default': 'Float32'}}
