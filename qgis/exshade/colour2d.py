"""Two-light colour shading (exshade:colour2d): the shadings c and c' from
two lights, coloured by a 2D colour map (--colormap2d, -az2)."""

from . import options as opts
from .algorithm import ExshadeAlgorithm


class ColourShadeAlgorithm(ExshadeAlgorithm):
    NAME = 'colour2d'
    DISPLAY_NAME = 'Two-light colour shading'
    SUMMARY = ('Shades with two lights, at the azimuth and at the second '
               'azimuth (both at the altitude), and colours the pair of '
               'shadings (c, c\') with a 2D colour map: duotone, gray2d or an '
               'image. See Colour, two lights and tints in exshade(1).')
    OPTION_KEYS = ['COLORMAP2D', 'COLORMAP2D_FILE', 'AZIMUTH2'] + \
        opts.SHADING + opts.OUTPUT
    OVERRIDES = {'COLORMAP2D': {'default': opts.COLORMAPS_2D[0], 'optional': False}}
