"""exshade's command-line options as the plugin offers them: one table.

This is the only place that knows exshade's options: the flag, the default
exshade itself uses, the lists of names, and the words of the man page
(man/exshade.1, OPTIONS).  The algorithms pick options from it by key and
algorithm.py turns them into Processing parameters and into a command line.
Plain Python, no QGIS: qgis/tests/options_sync.py checks the table against
`exshade --help` (every flag exists, the defaults and the lists of names
agree), so a change to the command line shows up there.

An option whose value is unset, or equal to exshade's own default, is not
passed at all: exshade decides, so the plugin renders what the command
renders with the same options.  Ranges are checked by exshade, not by the
dialog, so its error message (and its limits) are the ones the user sees.
"""

# The lists of names, each in the order of the man page; the first is
# exshade's default where there is one.
METHODS = ('exaggerated', 'toon', 'cosine', 'lambert', 'multidirectional',
           'combined', 'igor', 'curvature', 'svf', 'openness',
           'openness-negative', 'slope', 'texture')
# The shadings (the lit methods) and the two openness methods: parts of it.
SHADINGS = METHODS[:8]
OPENNESS = ('openness', 'openness-negative')
PRESETS = ('vat',)
SMOOTHINGS = ('pyramid', 'exact')
GRADIENTS = ('Horn', 'ZevenbergenThorne')
OUTPUT_TYPES = ('Byte', 'UInt16', 'Float32')
COLORMAPS = ('gray', 'gamma', 'gooch')
COLORMAPS_2D = ('duotone', 'gray2d')
BLENDS = ('multiply', 'soft')
TILE_FORMATS = ('png', 'webp')


class Option:
    """One option of the command line.

    kind: 'enum', 'number', 'int', 'band', 'point', 'file', 'string',
    'options' (creation options, repeated -co), 'bool' (a flag) or
    'extra' (free command-line text).
    default: the value exshade uses when the option is absent, or None when
    that depends on the raster or on other options (then the parameter is
    "not set" unless the user sets it).
    auto: a value that means "exshade's default" (0 for b, s, R).
    subset: the choices are some of the names --help lists, in its order.
    """

    def __init__(self, key, flag, kind, label, help, default=None,
                 choices=(), auto=None, advanced=False, file_filter='',
                 subset=False):
        self.key = key
        self.flag = flag
        self.kind = kind
        self.label = label
        self.help = help
        self.default = default
        self.choices = tuple(choices)
        self.auto = auto
        self.advanced = advanced
        self.file_filter = file_filter
        self.subset = subset


OPTIONS = [
    Option('METHOD', '-m', 'enum', 'Shading method',
           'exaggerated (the default: soft-toon shading at many scales), '
           'toon, cosine, lambert, multidirectional, combined, igor or '
           'curvature. See Methods in exshade(1).',
           default='exaggerated', choices=SHADINGS, subset=True),
    Option('BOTTOM', '-m', 'enum', 'Bottom method (under the layers)',
           'The method whose tone the layers go over: any of exshade\'s '
           '(not set: the preset\'s, lambert for vat, else exaggerated). See '
           'Layers in exshade(1).', choices=METHODS),
    Option('OPENNESS', '-m', 'enum', 'Openness',
           'openness (positive: ridges bright) or openness-negative (the '
           'openness of the terrain upside down: hollows dark). See '
           'Sky-view factor and openness in exshade(1).',
           choices=OPENNESS, subset=True),
    Option('RADIUS', '--radius', 'string',
           'Search radius R (pixels, or a ground distance: 300m, 1.5km)',
           'How far the horizon search looks: a bare number of pixels of the '
           'finer direction of the raster\'s centre row, 1..10000, or a '
           'ground distance with its unit (300m, 1.5km, 1000ft) (default '
           '10). The search is round on the ground whatever the pixels.',
           default='10'),
    Option('DIRECTIONS', '--directions', 'int', 'Number of search directions',
           'Directions of the horizon search, 1..360 (default 16), counter-'
           'clockwise from north as RVT counts them.', default=16),
    Option('NOISE', '--noise-removal', 'int', 'Noise removal level (0..3)',
           'Ignore the nearest 0, 10, 20 or 40 % of the radius: level 0 (the '
           'default), 1, 2 or 3, as RVT\'s.', default=0, advanced=True),
    Option('STRETCH', '--stretch', 'string', 'Stretch LO,HI of the tone',
           'The values of the quantity that map to black and white in Byte '
           'and UInt16 output, as LO,HI (not set: RVT\'s, svf 0.6375,1, '
           'openness 60,95, negative openness and slope inverted).',
           advanced=True),
    Option('PRESET', '--preset', 'enum', 'Preset',
           'vat: RVT\'s VAT for general terrain (hillshade at 315/35 with '
           'slope, openness and sky-view factor blended over it, Byte in '
           'RVT\'s encoding). Not set: only the layers below.',
           choices=PRESETS),
    Option('LAYERS', '--layer', 'layers', 'Layers (METHOD:MODE:OPACITY[:LO:HI] ...)',
           'Layers over the bottom method\'s tone, bottom to top, separated '
           'by spaces: METHOD:MODE:OPACITY or METHOD:MODE:OPACITY:LO:HI, MODE '
           'normal, multiply, screen, overlay, soft or luminosity (for '
           'example svf:multiply:0.5). After the preset\'s.'),
    Option('AERIAL', '--aerial', 'number', 'Aerial perspective S (0: off)',
           'Aerial perspective, 0..1 (default 0, off): contrast fades toward '
           'lower ground, the lowest keeping 1 - S of it. See Aerial '
           'perspective in exshade(1).', default=0),
    Option('BAND', '-b', 'band', 'Band number',
           'Input band, from 1 to the number of bands (default 1). Its data '
           'type must be real: complex bands are refused.', default=1),
    Option('AZIMUTH', '-az', 'number', 'Azimuth of the light',
           'Light azimuth az, in degrees clockwise from north (default 315, '
           'the north-west). Any finite number is accepted.', default=315),
    Option('ALTITUDE', '-alt', 'number', 'Altitude of the light',
           'Light altitude alt, in degrees above the horizon, 0..90 '
           '(default 45).', default=45),
    Option('ZFACTOR', '-z', 'number', 'Z factor (vertical exaggeration)',
           'Vertical exaggeration: heights are multiplied by F, > 0 '
           '(default 1). Heights in feet need nothing: the band\'s unit (ft, '
           'us-ft) converts them to the CRS\'s unit.', default=1),
    Option('ALG', '-alg', 'enum', 'Gradient algorithm',
           'Slopes of the finest normals: Horn (the default, 3x3) or '
           'ZevenbergenThorne (4 neighbours), as gdaldem -alg; for every '
           'method.', default='Horn', choices=GRADIENTS, advanced=True),
    Option('SCALE', '-s', 'number',
           'Scale (ratio of vertical units to horizontal), 0 for automatic',
           'Horizontal units times F give vertical units, as in gdaldem, '
           '> 0 (default: from the CRS, see Ground geometry: geographic '
           'rasters are measured on the ellipsoid, so no 111120 is needed). '
           '0 leaves it to exshade.', default=0, auto=0),
    Option('EXAGGERATION', '-a', 'number', 'Exaggeration a (soft-toon gain)',
           'Soft-toon gain a, 0..1e9 (default 30; 3 with the curvature '
           'method), used by exaggerated, toon and curvature. Larger values '
           'make the clamp sharper and the detail stronger; with 0, toon and '
           'curvature are a flat grey and exaggerated shows only its base '
           'coat. Not set: exshade\'s default for the method.'),
    Option('SCALES', '-n', 'int',
           'Number of smoothing scales b, 0 for automatic',
           'Number of smoothing scales b, a whole number 1..16 (default: '
           'from the raster size, 2..13, see Scales and weights). 0 leaves '
           'it to exshade.', default=0, auto=0),
    Option('POWER', '-p', 'number', 'Power p of the band weights',
           'Power P: the band weights k_i are proportional to sigma_i^P, '
           '-10..10 (default -0.5).', default=-0.5, advanced=True),
    Option('SIGMA', '--sigma', 'string',
           'Finest smoothing width sigma1 (pixels, or a ground width: 30m, 1.5km)',
           'Finest smoothing width sigma1: a width on the ground with its '
           'unit (30m, 1.5km, 100ft), or a bare number of pixels of the finer '
           'direction of the raster\'s centre row (default 1). The smoothing '
           'is round on the ground whatever the pixels. See Smoothing round '
           'on the ground.', default='1', advanced=True),
    Option('CONTRAST', '--contrast', 'number', 'Contrast K (sum of the band weights)',
           'Sum K of the band weights k_0 .. k_b, 0..1e9 (default 1; beyond '
           'some tens, every term is saturated anyway).', default=1,
           advanced=True),
    Option('SMOOTH', '--smooth', 'enum', 'Smoothing',
           'How the smoothed normals are computed: pyramid (the default: a '
           'Gaussian pyramid, close to exact and faster), exact (the '
           'reference: the sampled Gaussian truncated at 4 sigma, slower for '
           'wide scales). See Smoothing.', default='pyramid', choices=SMOOTHINGS,
           advanced=True),
    Option('PRINCIPAL', '--principal', 'number',
           'Principal-direction light adjustment S (0: off)',
           'Principal-direction light adjustment of strength S, 0..1e6 '
           '(default 0, off): each band\'s light is nudged toward the first '
           'principal direction with s = S sigma_i^2 (ground units). See '
           'Principal directions.', default=0, advanced=True),
    Option('FOCUS', '--focus', 'point', 'Attention: focus point',
           'Attention: the detail fades with ground distance from this '
           'point (converted to the input\'s CRS); multiscale methods only. '
           'See Attention.', advanced=True),
    Option('FOCUS_RADIUS', '--focus-radius', 'number',
           'Focus radius R (ground units of the input\'s CRS), 0 for automatic',
           'The ground distance, > 0, at which the finest detail band is '
           'gone (default: a quarter of the raster\'s smaller side); only '
           'with a focus point. 0 leaves it to exshade.', default=0, auto=0,
           advanced=True),
    Option('DETAIL', '--detail', 'number', 'Detail alpha',
           'The order alpha of the fractional Laplacian, 0..2 (default 2/3, '
           'Brown\'s usual value): 0 gives the heights themselves, '
           'normalised; the larger, the finer the detail that shows; 2 is '
           'the Laplacian.', default=2.0 / 3),
    Option('ENHANCE', '--enhance', 'number', 'Enhance E (the tone\'s contrast)',
           'The tone\'s contrast E, -20..20 (default 2; typically -4 to '
           '10): c = 1/2 + 1/2 tanh(t 2^(E/2 - 1)). It does not change t, '
           'the Float32 output.', default=2),
    Option('COLORMAP', '--colormap', 'enum', 'Colour map of the shading',
           '1D colour map of the shading c: gray, gamma or gooch (not set: '
           'the plain grey levels). See Colour, two lights and tints.',
           choices=COLORMAPS, advanced=True),
    Option('GAMMA', '--gamma', 'number', 'Gamma G of the gamma colour map',
           'Exponent of the gamma map, c^(1/G), > 0 and at most 1e6 '
           '(default 2.2); only with the gamma colour map.', default=2.2,
           advanced=True),
    Option('COLORMAP2D', '--colormap2d', 'enum', '2D colour map',
           '2D colour map of (c, c\'), the shadings from the two lights: '
           'duotone or gray2d (or an image file, below).',
           default=None, choices=COLORMAPS_2D),
    Option('COLORMAP2D_FILE', '--colormap2d', 'file',
           '2D colour map image (instead of the named map)',
           'An image file read as the 2D colour map: c along x, c\' along y. '
           'When set, it replaces the named map.',
           file_filter='Images (*.png *.tif *.tiff *.jpg *.jpeg);;All files (*)'),
    Option('AZIMUTH2', '-az2', 'number', 'Azimuth of the second light',
           'Azimuth of the second light, like the azimuth (default 45, the '
           'north-east); its altitude is the altitude of the first.',
           default=45),
    Option('TINT', '--tint', 'file', 'Hypsometric tint (colour-relief file)',
           'Hypsometric tint: a gdaldem color-relief file indexed by height, '
           'blended with the shading.',
           file_filter='Colour-relief files (*.txt *.cpt *.clr);;All files (*)'),
    Option('BLEND', '--blend', 'enum', 'Blend mode',
           'How the tint and the shading combine: multiply (the default) or '
           'soft (soft light).', default='multiply', choices=BLENDS),
    Option('ALPHA', '-alpha', 'bool', 'Add an alpha band (0 on nodata)',
           'Add an alpha band, 0 on nodata.', default=False, advanced=True),
    Option('OUTPUT_TYPE', '-ot', 'enum', 'Output data type',
           'Byte (the default), UInt16 or Float32. See Output values. EXR '
           'output is always Float32.', default='Byte', choices=OUTPUT_TYPES,
           advanced=True),
    Option('CREATION_OPTIONS', '-co', 'options', 'Creation options',
           'Creation options passed to the driver, as in gdal_translate '
           '(NAME=VALUE, several separated by |). GeoTIFF is tiled unless '
           'TILED or BLOCKYSIZE is given.', advanced=True),
    Option('ZOOM', '--zoom', 'string', 'Zooms (MIN-MAX, empty for automatic)',
           'The pyramid\'s zooms, MIN-MAX or one zoom, 0..30 (default: from '
           'the DEM\'s native zoom down to the zoom where it fits in one '
           'tile). See Web map tiles in exshade(1).'),
    Option('TILE_SIZE', '--tile-size', 'int', 'Tile size in pixels (256 or 512)',
           'Tile side in pixels, 256 or 512 (default 256).', default=256),
    Option('TILE_FORMAT', '--tile-format', 'enum', 'Tile image format',
           'png (the default: grey, or RGB with a colour map or a tint, with '
           'alpha) or webp (lossless RGBA).', default='png',
           choices=TILE_FORMATS),
    Option('ZOOM_EXAGGERATION', '--zoom-exaggeration', 'number',
           'Zoom exaggeration E per zoom below the native one, 0 for automatic',
           'The z factor is multiplied by E for each zoom below the DEM\'s '
           'native zoom, > 0 (default 2^0.3 = 1.2311, the slope gain per '
           'zoom of MapLibre\'s hillshade; 1 for none). 0 leaves it to '
           'exshade.', default=0, auto=0),
    Option('TILE_NAME', '--tile-name', 'string', 'Name of the pyramid',
           'The pyramid\'s name in the MBTiles metadata and its attribution '
           '(default: the input file\'s name without its extension).'),
    Option('EXTRA', '', 'extra', 'Additional command-line parameters',
           'Further exshade options, as on the command line (for example '
           '--mem-limit 2G -j 2); see exshade(1).', advanced=True),
]

BY_KEY = {o.key: o for o in OPTIONS}

# The analytic methods' options (Sky-view factor, Openness, Slope).
GEOMETRY = ['BAND', 'ZFACTOR', 'SCALE']
SEARCH = ['RADIUS', 'DIRECTIONS', 'NOISE']

# The options of every algorithm, after its own ones.
SHADING = ['METHOD', 'BAND', 'AZIMUTH', 'ALTITUDE', 'ZFACTOR', 'ALG', 'SCALE',
           'EXAGGERATION', 'SCALES', 'POWER', 'SIGMA', 'CONTRAST', 'SMOOTH',
           'PRINCIPAL', 'FOCUS', 'FOCUS_RADIUS']
OUTPUT = ['ALPHA', 'OUTPUT_TYPE', 'CREATION_OPTIONS', 'EXTRA']
# Texture shading's: no light, no slopes, no scales.
TEXTURE = ['DETAIL', 'ENHANCE', 'BAND', 'ZFACTOR', 'SCALE']
# A pyramid's own (exshade --tiles), before its shading and colour options.
TILES = ['ZOOM', 'TILE_SIZE', 'TILE_FORMAT', 'ZOOM_EXAGGERATION', 'TILE_NAME']


def is_default(option, value):
    """True when passing VALUE would change nothing: unset, automatic, or
    exshade's own default."""
    if value is None or value == '':
        return True
    if option.auto is not None and value == option.auto:
        return True
    if option.default is None:
        return False
    if option.kind in ('number', 'int', 'band'):
        return float(value) == float(option.default)
    return value == option.default


def number_text(value):
    """A number as exshade reads it: decimal, the shortest exact text
    (repr gives back the same double), no hexadecimal, no exponent
    surprises ('1e-05' is fine for exshade)."""
    value = float(value)
    if value == int(value) and abs(value) < 1e15:
        return str(int(value))
    return repr(value)
