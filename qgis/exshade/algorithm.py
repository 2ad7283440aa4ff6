"""The common part of the algorithms: Processing parameters made from the
options table, the exshade command line made from the parameters (as
QGIS's GdalAlgorithm.getConsoleCommands does for GDAL's tools), the run.

Each algorithm (shade.py, colour2d.py, tint.py, svf.py, openness.py,
slope.py, layered.py,
texture.py) only names itself and lists its options:
OPTION_KEYS, OVERRIDES for a default or a required parameter of its own,
and FIXED for arguments it always passes (its method).
"""

import os
import shlex

from qgis.PyQt.QtCore import QCoreApplication
from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingParameterBand,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPoint,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterRasterLayer,
    QgsProcessingParameterString,
    QgsRasterFileWriter,
)

from . import options as opts
from . import runner
from .executable import exshade_path



class ExshadeAlgorithm(QgsProcessingAlgorithm):
    INPUT = 'INPUT'
    OUTPUT = 'OUTPUT'
    # the subclass's
    NAME = ''
    DISPLAY_NAME = ''
    SUMMARY = ''
    OPTION_KEYS = []
    # key -> {'default': ..., 'optional': bool, 'always': bool (passed
    # whenever set: exshade's own default depends on other options)}
    OVERRIDES = {}
    FIXED = []          # arguments always passed first (-m svf)

    def tr(self, text):
        return QCoreApplication.translate('exshade', text)

    def createInstance(self):  # noqa: N802
        return type(self)()

    def name(self):
        return self.NAME

    def displayName(self):  # noqa: N802
        return self.tr(self.DISPLAY_NAME)

    def group(self):
        return self.tr('Raster terrain analysis')

    def groupId(self):  # noqa: N802
        return 'rasterterrainanalysis'

    def shortHelpString(self):  # noqa: N802
        lines = [self.tr(self.SUMMARY), '']
        for key in self.OPTION_KEYS:
            o = opts.BY_KEY[key]
            flag = ' ({})'.format(o.flag) if o.flag else ''
            lines.append('<b>{}</b>{}: {}'.format(self.tr(o.label), flag,
                                                  self.tr(o.help)))
        lines += ['', self.tr('Runs the exshade command; see exshade(1), the '
                              'man page, for the methods and formulas.')]
        return '<br>'.join(lines)

    def helpUrl(self):  # noqa: N802
        return ''

    def tags(self):
        return self.tr('hillshade,relief,shading,exaggerated,dem,terrain').split(',')

    # -- parameters -------------------------------------------------------

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterRasterLayer(
            self.INPUT, self.tr('Input layer (DEM)')))
        for key in self.OPTION_KEYS:
            param = self._parameter(opts.BY_KEY[key], self.OVERRIDES.get(key, {}))
            self.addParameter(param)
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT, self.tr('Output raster (shaded relief)')))

    def _parameter(self, o, over):
        default = over.get('default', o.default)
        optional = over.get('optional', True)
        label = self.tr(o.label)
        if o.kind == 'enum':
            p = QgsProcessingParameterEnum(
                o.key, label, options=list(o.choices), allowMultiple=False,
                defaultValue=default, optional=optional,
                usesStaticStrings=True)
        elif o.kind in ('number', 'int'):
            # No range here: exshade checks it and says why (one source).
            t = QgsProcessingParameterNumber.Integer if o.kind == 'int' \
                else QgsProcessingParameterNumber.Double
            p = QgsProcessingParameterNumber(o.key, label, type=t,
                                             defaultValue=default,
                                             optional=optional)
        elif o.kind == 'band':
            p = QgsProcessingParameterBand(o.key, label, defaultValue=default,
                                           parentLayerParameterName=self.INPUT,
                                           optional=optional)
        elif o.kind == 'point':
            p = QgsProcessingParameterPoint(o.key, label, defaultValue=default,
                                            optional=optional)
        elif o.kind == 'file':
            p = QgsProcessingParameterFile(o.key, label, defaultValue=default,
                                           optional=optional,
                                           fileFilter=o.file_filter)
        elif o.kind == 'bool':
            p = QgsProcessingParameterBoolean(o.key, label, defaultValue=default,
                                              optional=optional)
        elif o.kind == 'options':
            p = QgsProcessingParameterString(o.key, label, defaultValue=default,
                                             optional=optional)
            # GDAL provider's widget for creation options
            p.setMetadata({'widget_wrapper': {
                'class': 'processing.algs.gdal.ui.RasterOptionsWidget.RasterOptionsWidgetWrapper'}})
        else:  # 'string', 'layers', 'extra'
            p = QgsProcessingParameterString(o.key, label, defaultValue=default,
                                             optional=optional)
        p.setHelp(self.tr(o.help))
        if o.advanced:
            p.setFlags(p.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
        return p

    # -- the command line -------------------------------------------------

    def value(self, o, parameters, context, layer):
        """The parameter's value as exshade's text, or None to pass nothing."""
        key = o.key
        if o.kind == 'enum':
            v = self.parameterAsEnumString(parameters, key, context)
        elif o.kind == 'number':
            v = None if parameters.get(key) is None else \
                self.parameterAsDouble(parameters, key, context)
        elif o.kind in ('int', 'band'):
            v = None if parameters.get(key) is None else \
                self.parameterAsInt(parameters, key, context)
        elif o.kind == 'point':
            if parameters.get(key) in (None, ''):
                return None
            pt = self.parameterAsPoint(parameters, key, context, layer.crs())
            return '{},{}'.format(opts.number_text(pt.x()), opts.number_text(pt.y()))
        elif o.kind == 'bool':
            v = self.parameterAsBoolean(parameters, key, context)
        elif o.kind == 'file':
            v = self.parameterAsFile(parameters, key, context)
        else:
            v = self.parameterAsString(parameters, key, context)
        over = self.OVERRIDES.get(key, {})
        forced = key in self.OVERRIDES and not over.get('optional', True)
        if over.get('always') and v not in (None, ''):
            forced = True
        if not forced and opts.is_default(o, v):
            return None
        if o.kind in ('number', 'int', 'band'):
            return opts.number_text(v)
        return v

    def input_layer(self, parameters, context):
        """The INPUT layer, which exshade reads through GDAL."""
        layer = self.parameterAsRasterLayer(parameters, self.INPUT, context)
        if layer is None:
            raise QgsProcessingException(self.invalidRasterError(parameters, self.INPUT))
        if layer.providerType() != 'gdal':
            raise QgsProcessingException(
                'exshade reads rasters through GDAL; {} is a {} layer: save '
                'it as a GeoTIFF first'.format(layer.name(), layer.providerType()))
        return layer

    def arguments(self, parameters, context):
        """exshade's arguments for PARAMETERS (without the program)."""
        layer = self.input_layer(parameters, context)
        output = self.parameterAsOutputLayer(parameters, self.OUTPUT, context)
        args, extra = self.option_arguments(parameters, context, layer)
        fmt = output_format(output)
        if fmt:
            args += ['-of', fmt]
        return args + extra + [layer.source(), output], output

    def option_arguments(self, parameters, context, layer):
        """The options' arguments, and the extra command-line text's."""
        chosen = []
        for key in self.OPTION_KEYS:
            o = opts.BY_KEY[key]
            v = self.value(o, parameters, context, layer)
            if v is not None:
                chosen.append((o, v))
        # a file given for a map replaces its name (--colormap2d)
        files = {o.flag for o, v in chosen if o.kind == 'file'}
        chosen = [(o, v) for o, v in chosen if o.kind == 'file' or o.flag not in files]
        args, extra = list(self.FIXED), []
        for o, v in chosen:
            if o.kind == 'bool':
                if v:
                    args.append(o.flag)
            elif o.kind == 'options':
                for co in v.split('|'):
                    if co.strip():
                        args += ['-co', co.strip()]
            elif o.kind == 'extra':
                extra = shlex.split(v)
            elif o.kind == 'layers':
                for spec in v.split():
                    args += [o.flag, spec]
            else:
                args += [o.flag, v]
        return args, extra

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        args, output = self.arguments(parameters, context)
        command = [exshade_path()] + args
        feedback.pushCommandInfo(' '.join(shlex.quote(a) for a in command))
        try:
            runner.run(command, feedback, output=output)
        except runner.Cancelled:
            feedback.pushInfo(self.tr('Cancelled: exshade stopped, no output written.'))
            return {}
        except runner.Failed as e:
            raise QgsProcessingException(str(e))
        return {self.OUTPUT: output}


def output_format(path):
    """The -of for OUTPUT's extension, or None for GeoTIFF (exshade's
    default, as `exshade dem.tif out.tif` writes)."""
    ext = os.path.splitext(path)[1].lower().lstrip('.')
    if ext in ('', 'tif', 'tiff'):
        return None
    if ext == 'exr':
        return 'EXR'       # written by exshade with OpenEXR
    driver = QgsRasterFileWriter.driverForExtension(ext)
    return driver or None
