"""Texture shading (exshade:texture): Leland Brown's, -m texture, with its
detail and enhancement; Float32 output holds t itself."""

from . import options as opts
from .algorithm import ExshadeAlgorithm


class TextureAlgorithm(ExshadeAlgorithm):
    NAME = 'texture'
    DISPLAY_NAME = 'Texture shading'
    SUMMARY = ('Texture shading (Leland Brown, 2010 and 2014): the '
               'fractional Laplacian of the heights, which shows the '
               'drainage network and the ridges at every scale without a '
               'light. Byte and UInt16 output hold the tone, Float32 the '
               'values t themselves (those of Brown\'s texture program). Holes '
               'are filled smoothly for the filter and are nodata in the '
               'output; any size renders within the memory limit. See '
               'texture under Methods in exshade(1).')
    OPTION_KEYS = opts.TEXTURE + ['COLORMAP', 'GAMMA', 'TINT', 'BLEND'] + \
        opts.OUTPUT
    FIXED = ['-m', 'texture']

    def tags(self):
        return self.tr('texture,relief,shading,drainage,dem,terrain').split(',')
