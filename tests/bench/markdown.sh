# markdown.sh - sourced by the benchmarks after setting $top: prints the
# machine line (machine.sh) and defines bench_markdown, which writes a
# benchmark's table into doc/benchmarks.md.
#
#   bench_markdown NAME SETTINGS < TABLE
#
# replaces the lines between "<!-- bench:NAME -->" and "<!-- /bench:NAME -->"
# in $BENCH_DOC (default $top/doc/benchmarks.md) with a line saying which
# script ran with which SETTINGS, on which CPU (the machine line), with
# which GDAL and on which day, then the markdown TABLE read from standard
# input.  A section not in the file yet is added at its end.  BENCH_DOC=-
# prints the section instead of writing it (to try a script).
. "$top/tests/bench/machine.sh"

bench_markdown() {
	local name=$1 settings=$2 doc=${BENCH_DOC:-$top/doc/benchmarks.md} body gdal
	body=$(mktemp "${TMPDIR:-/tmp}/exshade-bench-md.XXXXXX")
	gdal=$(gdalinfo --version 2>/dev/null | sed 's/,.*//')
	{
		printf '`tests/bench/%s`%s, %s, %s: `%s`\n\n' "$name" \
			"${settings:+ ($settings)}" "$(date -u +%Y-%m-%d)" \
			"${gdal:-GDAL unknown}" "$(bench_machine)"
		cat
	} > "$body"
	if [ "$doc" = - ]; then
		cat "$body"; rm -f "$body"; return 0
	fi
	[ -f "$doc" ] || : > "$doc"
	awk -v begin="<!-- bench:$name -->" -v end="<!-- /bench:$name -->" -v body="$body" '
		function put() { while ((getline l < body) > 0) print l; close(body) }
		$0 == begin { print; put(); skip = 1; found = 1; next }
		$0 == end { skip = 0 }
		!skip { print }
		END {
			if (skip) { print begin " has no end marker" > "/dev/stderr"; exit 1 }
			if (!found) { print ""; print begin; put(); print end }
		}' "$doc" > "$doc.tmp" && mv "$doc.tmp" "$doc" ||
		{ rm -f "$body" "$doc.tmp"; return 1; }
	rm -f "$body"
	echo "wrote the $name section of $doc"
}
