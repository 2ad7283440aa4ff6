#!/bin/sh
# Every option in --help is in the man page, the man page's OPTIONS are
# --help's in its order, and --help/--version work.
. "$SRCDIR/tests/lib.sh"
"$EXSHADE" --help > "$WORK/help"; rc=$?
[ $rc -eq 0 ] && ok "--help exits 0" || bad "--help exit $rc"
"$EXSHADE" --version | grep -q '^exshade [0-9]' && ok "--version" || bad "--version"
MAN=$SRCDIR/man/exshade.1
# The man page rendered to plain text when groff is here; else the source
# with roff's \- unescaped.
if command -v groff > /dev/null; then
	groff -man -Tutf8 "$MAN" 2> /dev/null | sed 's/.\x08//g; s/\xe2\x80\x90/-/g; s/\xe2\x88\x92/-/g' > "$WORK/man"
else
	sed 's/\\-/-/g; s/\\f[BIRP]//g' "$MAN" > "$WORK/man"
fi
opts=$(grep -oE '^  +-[-a-z_]+(, --[a-z0-9-]+)?' "$WORK/help" | tr ',' '\n' | tr -d ' ')
[ -n "$opts" ] || bad "no options found in --help"
for o in $opts; do
	grep -qF -- "$o" "$WORK/man" && ok "man page documents $o" || bad "man page lacks $o"
done
# And the other way: the first name of each .TP entry under OPTIONS, in
# order, is the first name of each --help line, in order (the option
# table's order).
awk '/^\.SH OPTIONS/ { f = 1; next } /^\.SH / { f = 0 } f && prev == ".TP" { print } { prev = $0 }' "$MAN" |
	sed 's/\\-/-/g' | awk '{ for (i = 2; i <= NF; i++) { t = $i; gsub(/[",]/, "", t)
		if (t ~ /^-/) { print t; break } } }' > "$WORK/man-opts"
grep -oE '^  +-[-a-zA-Z0-9_]+' "$WORK/help" | tr -d ' ' > "$WORK/help-opts"
if [ -s "$WORK/man-opts" ] && cmp -s "$WORK/man-opts" "$WORK/help-opts"; then
	ok "the man page's OPTIONS are --help's $(wc -l < "$WORK/help-opts") options, in its order"
else
	bad "the man page's OPTIONS and --help differ (< man, > help):"
	diff "$WORK/man-opts" "$WORK/help-opts" | sed 's/^/    /'
fi
for o in exaggerated toon cosine lambert; do
	grep -q "$o" "$WORK/help" && grep -q "$o" "$WORK/man" && ok "method $o in help and man" || bad "method $o missing"
done
grep -q 'EXIT STATUS' "$WORK/man" && ok "man: EXIT STATUS" || bad "man: no EXIT STATUS"
finish
