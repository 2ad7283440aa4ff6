# lib.sh - shared helpers for the shell tests (sourced).
# Environment from the harness: EXSHADE, TOOLS, SRCDIR, SAMPLES, SHARED_DATA.
set -u
: "${EXSHADE:?run through make check}"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/exshade-test.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
FAILS=0
CASES=0

ok()   { CASES=$((CASES + 1)); echo "ok - $*"; }
bad()  { CASES=$((CASES + 1)); FAILS=$((FAILS + 1)); echo "FAIL - $*"; }
check() { # check NAME CMD...: the command must succeed
	local name=$1; shift
	if "$@" > "$WORK/check.out" 2>&1; then ok "$name"
	else bad "$name"; sed 's/^/    /' "$WORK/check.out"; fi
}
finish() {
	echo "$CASES cases, $FAILS failed"
	[ "$FAILS" -eq 0 ] || exit 1
	exit 0
}

# Skip the whole test when the shared real DEMs are absent (a user's clone).
need_shared_data() {
	if [ ! -d "$SHARED_DATA" ]; then
		echo "SKIP: $SHARED_DATA not found (the real DEMs are only in CI)"
		exit 77
	fi
}

# expect_error NAME STATUS REGEX -- exshade ARGS...
# exit status STATUS, exactly one stderr line starting "exshade: " and
# matching REGEX, nothing on stdout.
expect_error() {
	local name=$1 want=$2 re=$3; shift 4
	local rc=0
	"$EXSHADE" "$@" > "$WORK/out" 2> "$WORK/err" || rc=$?
	local lines; lines=$(wc -l < "$WORK/err")
	if [ "$rc" -ne "$want" ]; then
		bad "$name: exit $rc, expected $want"; sed 's/^/    /' "$WORK/err"
	elif [ "$lines" -ne 1 ] || ! grep -q '^exshade: ' "$WORK/err"; then
		bad "$name: expected one 'exshade:' line, got:"; sed 's/^/    /' "$WORK/err"
	elif ! grep -Eq -- "$re" "$WORK/err"; then
		bad "$name: message does not match /$re/:"; sed 's/^/    /' "$WORK/err"
	elif [ -s "$WORK/out" ]; then
		bad "$name: wrote to stdout"
	else
		ok "$name ($(cat "$WORK/err"))"
	fi
}

# No file beside OUTPUT: neither OUTPUT nor a temporary.
no_leftovers() {
	local dir; dir=$(dirname "$1")
	if ls -a "$dir" | grep -q '\.exshade-'; then return 1; fi
	[ ! -e "$1" ]
}

checksum() { gdalinfo -checksum "$1" | sed -n 's/.*Checksum=\([0-9]*\).*/\1/p' | head -1; }

# A Python with numpy and GDAL's bindings for reference computations:
# Debian's (python3-gdal, python3-numpy), or whatever python3 has them.
# Empty when there is none; tests that need it skip.
PYTHON=
for p in /usr/bin/python3 python3; do
	if "$p" -c 'import numpy; from osgeo import gdal' 2> /dev/null; then
		PYTHON=$p; break
	fi
done
need_python() {
	if [ -z "$PYTHON" ]; then
		echo "SKIP: python3 with numpy and GDAL's bindings (Debian: python3-numpy python3-gdal) is needed"
		exit 77
	fi
}

# CHROMIUM: as given, else the first of chromium, chromium-browser and
# google-chrome on PATH; empty when there is none.  Exported.
find_chromium() {
	CHROMIUM=${CHROMIUM:-}
	if [ -z "$CHROMIUM" ]; then
		for c in chromium chromium-browser google-chrome; do
			if command -v "$c" > /dev/null 2>&1; then CHROMIUM=$c; break; fi
		done
	fi
	export CHROMIUM
}
