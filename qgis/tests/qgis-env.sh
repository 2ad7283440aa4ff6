# qgis-env.sh - sourced by the QGIS tests after tests/lib.sh: skip without
# QGIS, else a QGIS of their own in $WORK (a temporary HOME: profile,
# settings, XDG runtime folder), this source tree's plugin on
# QGIS_PLUGINPATH and enabled, the exshade under test first on PATH.
QGIS_PROCESS=/usr/bin/qgis_process.bin   # not the wrapper: --noversioncheck
QGIS_PYTHON=/usr/bin/python3             # Debian's, where python3-qgis is
if [ ! -x "$QGIS_PROCESS" ] || ! "$QGIS_PYTHON" -c 'import qgis.core' 2> /dev/null; then
	echo "SKIP: QGIS is not installed (Debian: qgis python3-qgis; /usr/bin/qgis_process.bin and qgis.core are needed)"
	exit 77
fi
export HOME="$WORK/home" XDG_RUNTIME_DIR="$WORK/xdg" QT_QPA_PLATFORM=offscreen
export XDG_CONFIG_HOME="$HOME/.config" XDG_DATA_HOME="$HOME/.local/share"
mkdir -p "$HOME" "$XDG_RUNTIME_DIR" "$WORK/bin"
chmod 700 "$XDG_RUNTIME_DIR"
export QGIS_PLUGINPATH="$SRCDIR/qgis" PYTHONDONTWRITEBYTECODE=1   # no __pycache__ in the source
# The plugin runs "exshade" from PATH: the binary under test.
ln -sf "$EXSHADE_REAL" "$WORK/bin/exshade"
export PATH="$WORK/bin:$PATH"
QGIS_INI="$HOME/.local/share/QGIS/QGIS3/profiles/default/QGIS/QGIS3.ini"

# qp ARGS...: qgis_process, its chatter about the runtime folder and
# Python deprecations dropped.
qp() { "$QGIS_PROCESS" "$@"; }
if ! qp plugins enable exshade > "$WORK/enable.out" 2>&1; then
	echo "FAIL - qgis_process plugins enable exshade:"; sed 's/^/    /' "$WORK/enable.out"
	exit 1
fi
