"""exshade: a QGIS Processing provider that runs the exshade command.

QGIS calls classFactory() for the plugin; qgis_process, and QGIS at start,
then call initProcessing(), which registers the provider.
"""


def classFactory(iface):  # noqa: N802 (QGIS's name)
    from .plugin import ExshadePlugin
    return ExshadePlugin(iface)
