"""Layered relief (exshade:layered): tones blended in layers (--layer),
RVT's VAT (--preset vat) as a choice, with aerial perspective."""

from . import options as opts
from .algorithm import ExshadeAlgorithm


class LayeredAlgorithm(ExshadeAlgorithm):
    NAME = 'layered'
    DISPLAY_NAME = 'Layered relief'
    SUMMARY = ('Blends the tones of several methods computed in one pass: '
               'the bottom method, then each layer by its blend mode and '
               'opacity. The vat preset is RVT\'s VAT for general terrain '
               '(hillshade, slope, openness and sky-view factor). See Layers '
               'in exshade(1).')
    OPTION_KEYS = ['PRESET', 'LAYERS', 'BOTTOM', 'AERIAL'] + opts.SEARCH + \
        ['AZIMUTH', 'ALTITUDE', 'ALG'] + opts.GEOMETRY + opts.OUTPUT
    # the preset sets the light and the gradient unless they are given
    OVERRIDES = {'AZIMUTH': {'default': None, 'always': True},
                 'ALTITUDE': {'default': None, 'always': True},
                 'ALG': {'default': None, 'always': True}}
