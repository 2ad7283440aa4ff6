"""Where the exshade program is: the provider's setting, else PATH."""

import os
import shutil

from qgis.core import QgsProcessingException, QgsSettings

SETTING = 'EXSHADE_PATH'       # Processing > Options > Providers > exshade


def configured_path():
    try:
        from processing.core.ProcessingConfig import ProcessingConfig
        value = ProcessingConfig.getSetting(SETTING)
    except Exception:          # Processing not initialised: read the store
        value = None
    if not value:
        value = QgsSettings().value('Processing/Configuration/' + SETTING, '')
    return (value or '').strip()


def exshade_path():
    path = configured_path()
    if path:
        if os.path.isdir(path):
            path = os.path.join(path, 'exshade')
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            raise QgsProcessingException(
                'exshade: the exshade set in Processing > Options > Providers '
                '> exshade ({}) is not an executable file'.format(path))
        return path
    found = shutil.which('exshade')
    if not found:
        raise QgsProcessingException(
            'exshade not found on PATH: install it (Debian: the exshade '
            'package) or set its path in Processing > Options > Providers '
            '> exshade')
    return found
