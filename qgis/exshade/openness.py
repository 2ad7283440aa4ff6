"""Openness (exshade:openness): -m openness or -m openness-negative,
RVT's positive and negative openness, Float32 by default (degrees)."""

from . import options as opts
from .algorithm import ExshadeAlgorithm


class OpennessAlgorithm(ExshadeAlgorithm):
    NAME = 'openness'
    DISPLAY_NAME = 'Openness'
    SUMMARY = ('Positive openness: 90 degrees less the mean elevation of the '
               'horizon over the directions of the search, as RVT computes '
               'it (ridges high, hollows low); negative openness is the '
               'openness of the terrain turned upside down. Float32 writes '
               'degrees, Byte and UInt16 the stretch (60..95 degrees, '
               'inverted for negative openness). See Sky-view factor and '
               'openness in exshade(1).')
    OPTION_KEYS = ['OPENNESS'] + opts.SEARCH + ['STRETCH', 'AERIAL'] + \
        opts.GEOMETRY + opts.OUTPUT
    OVERRIDES = {'OPENNESS': {'default': 'openness', 'optional': False},
                 'OUTPUT_TYPE': {'default': 'Float32'}}
