#!/bin/sh
# Many machines that share no filesystem: the GNU parallel recipe run as
# written, with a second "machine" made for the test: an sshd of its own
# (its own config file and host key, bound to 127.0.0.1 only, on a free
# high port, started and stopped by its PID) and a second unprivileged
# user (home in a folder of its own under /tmp, password field "*" so
# that the account is not locked, a key pair made for the test) who
# cannot read the first user's files; exshade installed in that user's
# ~/bin as on another machine.  The DEM reaches the other machine only
# through --basefile, each job's part comes back through --return, and
# --cleanup leaves nothing there; the parts equal the same jobs run
# locally, byte for byte.  The user, its group and home, the server and
# anything else the test added are gone at the end.  Skips (exit 77)
# where it is not root or sshd, ssh, rsync or GNU parallel is missing.
. "$SRCDIR/tests/lib.sh"
if [ "$(id -u)" -ne 0 ]; then
	echo "SKIP: needs root (it adds a user and runs an sshd of its own)"
	exit 77
fi
for t in /usr/sbin/sshd ssh ssh-keygen rsync useradd userdel usermod; do
	if ! command -v "$t" > /dev/null 2>&1; then
		echo "SKIP: no $t (Debian: openssh-server, openssh-client, rsync, passwd)"
		exit 77
	fi
done
if ! parallel --version 2> /dev/null | grep -q 'GNU parallel'; then
	echo "SKIP: GNU parallel is not installed (Debian: parallel)"
	exit 77
fi

# Everything added is taken away, on any exit: the server (by its PID),
# what the user still runs (by PID), the user and its group, its home,
# sshd's privilege separation folder if the test made it.
SSHD_PID= TUSER= THOME= MADE_PRIVSEP=
teardown() {
	if [ -n "$SSHD_PID" ]; then
		kill "$SSHD_PID" 2> /dev/null
		wait "$SSHD_PID" 2> /dev/null
		SSHD_PID=
	fi
	if [ -n "$TUSER" ]; then
		for p in $(ps -o pid= -u "$TUSER" 2> /dev/null); do kill "$p" 2> /dev/null; done
		userdel "$TUSER" 2> /dev/null && TUSER=
	fi
	[ -z "$THOME" ] || { rm -rf "$THOME"; THOME=; }
	[ -z "$MADE_PRIVSEP" ] || { rmdir /run/sshd 2> /dev/null; MADE_PRIVSEP=; }
}
trap 'teardown; rm -rf "$WORK"' EXIT
trap 'exit 1' HUP INT TERM

# ---- the second machine ----------------------------------------------
TUSER=
for i in 1 2 3 4 5 6 7 8 9; do
	u=exshade-ssh-$$-$i
	getent passwd "$u" > /dev/null || getent group "$u" > /dev/null || { TUSER=$u; break; }
done
[ -n "$TUSER" ] || { bad "no free user name"; finish; }
THOME=$(mktemp -d /tmp/exshade-ssh-home.XXXXXX)
if useradd -M -d "$THOME" -s /bin/sh "$TUSER" && usermod -p '*' "$TUSER"; then
	ok "user $TUSER (uid $(id -u "$TUSER")), home $THOME, password field '$(getent shadow "$TUSER" | cut -d: -f2)'"
else
	TUSER=; bad "useradd $TUSER failed"; finish
fi
ssh-keygen -q -t ed25519 -N '' -C exshade-test -f "$WORK/host_key"
ssh-keygen -q -t ed25519 -N '' -C exshade-test -f "$WORK/key"
mkdir -p "$THOME/.ssh" "$THOME/bin"
cp "$WORK/key.pub" "$THOME/.ssh/authorized_keys"
# exshade installed on the other machine: the binary under test, the
# user's own copy
cp "${EXSHADE_REAL:-$EXSHADE}" "$THOME/bin/exshade"
chown -R "$TUSER:" "$THOME"
chmod 700 "$THOME" "$THOME/.ssh"
chmod 600 "$THOME/.ssh/authorized_keys"
if [ ! -d /run/sshd ]; then     # sshd's privilege separation folder
	mkdir -m 755 /run/sshd && MADE_PRIVSEP=1
fi

# free_port: a port nothing listens on now (the kernel's choice of an
# ephemeral one: above 32767)
free_port() {
	"${PYTHON:-python3}" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
PORT=
for try in 1 2 3 4 5; do
	p=$(free_port)
	cat > "$WORK/sshd_config" <<EOF
Port $p
ListenAddress 127.0.0.1
HostKey $WORK/host_key
PidFile none
UsePAM no
PermitRootLogin no
AllowUsers $TUSER
PubkeyAuthentication yes
AuthorizedKeysFile .ssh/authorized_keys
PasswordAuthentication no
KbdInteractiveAuthentication no
StrictModes yes
X11Forwarding no
AllowTcpForwarding no
PrintMotd no
SetEnv PATH=$THOME/bin:/usr/local/bin:/usr/bin:/bin ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}
EOF
	/usr/sbin/sshd -D -e -f "$WORK/sshd_config" 2> "$WORK/sshd.log" &
	SSHD_PID=$!
	for _ in $(seq 100); do
		grep -q "^Server listening on 127.0.0.1 port $p\." "$WORK/sshd.log" && break
		kill -0 "$SSHD_PID" 2> /dev/null || break
		sleep 0.1
	done
	if grep -q "^Server listening on 127.0.0.1 port $p\." "$WORK/sshd.log"; then
		PORT=$p; break
	fi
	kill "$SSHD_PID" 2> /dev/null; wait "$SSHD_PID" 2> /dev/null; SSHD_PID=
done
if [ -z "$PORT" ]; then
	bad "sshd did not start:"; sed 's/^/    /' "$WORK/sshd.log"; finish
fi
n=$(grep -c '^Server listening' "$WORK/sshd.log")
if [ "$n" -eq 1 ]; then
	ok "sshd (pid $SSHD_PID) from $WORK/sshd_config, listening on 127.0.0.1 port $PORT only"
else
	bad "sshd listens on $n addresses: $(grep '^Server listening' "$WORK/sshd.log")"
fi
SSH="ssh -p $PORT -i $WORK/key -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null -o BatchMode=yes -o LogLevel=ERROR"
remote() { $SSH "$TUSER@127.0.0.1" "$@"; }

if [ "$(remote id -un 2> "$WORK/ssh.err")" = "$TUSER" ]; then
	ok "ssh $TUSER@127.0.0.1 with the test's key"
else
	bad "ssh as $TUSER failed:"; sed 's/^/    /' "$WORK/ssh.err" "$WORK/sshd.log"; finish
fi
here=$("$EXSHADE" --version 2>&1 | head -1)
there=$(remote exshade --version 2>&1 | head -1)
[ -n "$here" ] && [ "$here" = "$there" ] &&
	ok "the other machine runs the same exshade ($there) from ~/bin" ||
	bad "exshade there says '$there', here '$here'"

# This machine's side: the folder the recipe runs in (in WORK, mode
# 0700), exshade on PATH, parallel's citation notice silenced in a HOME of
# its own.
RUN=$WORK/run
mkdir -p "$RUN" "$WORK/bin" "$WORK/home/.parallel"
ln -s "$EXSHADE" "$WORK/bin/exshade"
touch "$WORK/home/.parallel/will-cite"
export PATH="$WORK/bin:$PATH" HOME="$WORK/home"
"$SAMPLES/make-sample" fractal "$RUN/dem.tif" 1024
chmod 700 "$WORK"
if remote "cat '$RUN/dem.tif' > /dev/null" 2> /dev/null || remote "ls '$WORK'" > /dev/null 2>&1; then
	bad "$TUSER can read $RUN/dem.tif or list $WORK"
else
	ok "$TUSER cannot read this user's files ($WORK, mode $(stat -c %a "$WORK"))"
fi
# The machines file: the other machine, one job at a time, and ":" this one.
echo "1/$SSH $TUSER@127.0.0.1" > "$RUN/machines"
echo "1/:" >> "$RUN/machines"

# ---- the jobs ----------------------------------------------------------
# JOB_MAKER says what the machines run.  exshade: the man page's recipe
# for a web map tile pyramid on machines that share no file system (the
# .nf block after "share no file system, with GNU", roff escapes undone;
# the README holds the same): --list-blocks prints one job a line,
# --block renders one into its own MBTiles file, --merge joins them; the
# merged file must equal the single run's bytes.  standin: a window of
# the DEM per job, cut by gdal_translate, each part against the same cut
# made here.
JOB_MAKER=${JOB_MAKER:-exshade}
recipe_exshade() {
	awk '/share no file system, with GNU$/ { f = 1 } f && /^\.nf$/ { p = 1; next }
		p && /^\.fi$/ { exit } p' "$SRCDIR/man/exshade.1" |
		sed -e 's/\\-/-/g' -e "s/\\\\(aq/'/g" -e 's/\\(ha/^/g' -e 's/\\e/\\/g'
}
check_exshade() {
	local zooms merged
	zooms=$(sed -n 's/^exshade --list-blocks --zoom \([0-9-]*\) .*/\1/p' "$RUN/recipe.sh")
	merged=$(sed -n 's/^exshade .*--merge \([^ ]*\) .*/\1/p' "$RUN/recipe.sh")
	[ -n "$zooms" ] && [ -n "$merged" ] || { echo "no --zoom or --merge in the recipe"; return 1; }
	"$EXSHADE" -q --tiles --zoom "$zooms" "$RUN/dem.tif" "$WORK/single.mbtiles" &&
	cmp "$WORK/single.mbtiles" "$RUN/$merged" &&
	echo "$(grep -c . "$RUN/jobs") parts merged into $merged: the bytes of exshade --tiles --zoom $zooms on one machine"
}
recipe_standin() {
	printf '%s\n' "0 0 200 100" "200 0 312 100" "0 100 256 412" "256 100 256 200" \
		"256 300 256 212" "100 50 77 99" > "$RUN/jobs"
	cat <<'EOF2'
parallel --sshloginfile machines --basefile dem.tif --return part-{#}.tif --cleanup \
	--colsep ' ' gdal_translate -q -srcwin {1} {2} {3} {4} dem.tif part-{#}.tif :::: jobs
EOF2
}
check_standin() {
	local i=0 x y w h
	while read -r x y w h; do
		i=$((i + 1))
		gdal_translate -q -srcwin "$x" "$y" "$w" "$h" "$RUN/dem.tif" "$WORK/local-$i.tif" &&
		cmp "$WORK/local-$i.tif" "$RUN/part-$i.tif" || return 1
	done < "$RUN/jobs"
	echo "$i parts, each the same bytes as the same window cut here"
}
# ------------------------------------------------------------------------
"recipe_$JOB_MAKER" > "$RUN/recipe.sh"
if [ "$JOB_MAKER" = exshade ]; then
	awk '/on machines that share no file system/ { f = 1; next }
		f && /^    / { p = 1; sub(/^    /, ""); print; next } p { exit }' \
		"$SRCDIR/README.md" > "$WORK/recipe-readme.sh"
	if grep -q '^parallel --sshloginfile machines ' "$RUN/recipe.sh" &&
	   cmp -s "$RUN/recipe.sh" "$WORK/recipe-readme.sh"; then
		ok "the recipe taken from the man page ($(wc -l < "$RUN/recipe.sh") lines), the same as the README's"
	else
		bad "the man page's recipe and the README's differ, or none was found:"
		diff "$RUN/recipe.sh" "$WORK/recipe-readme.sh" | sed 's/^/    /'
	fi
fi
# The recipe as written; the job log (which machine ran what) through
# parallel's PARALLEL variable, which adds options to every call.
if (cd "$RUN" && PARALLEL="--joblog $WORK/joblog" sh -e ./recipe.sh) > "$WORK/recipe.out" 2>&1; then
	ok "the recipe ($JOB_MAKER, $(grep -c . "$RUN/recipe.sh") lines) ran"
else
	bad "the recipe failed:"; sed 's/^/    /' "$WORK/recipe.out"
fi
there=$(awk -F'\t' -v u="$TUSER@" 'NR > 1 && index($2, u) && $7 == 0' "$WORK/joblog" | wc -l)
local_jobs=$(awk -F'\t' 'NR > 1 && $2 == ":" && $7 == 0' "$WORK/joblog" | wc -l)
all=$(grep -c . "$RUN/jobs")
if [ "$there" -ge 1 ] && [ "$local_jobs" -ge 1 ] && [ $((there + local_jobs)) -eq "$all" ]; then
	ok "$all jobs: $there on $TUSER@127.0.0.1, $local_jobs here, all exit 0"
else
	bad "jobs: $there there, $local_jobs here, of $all"; sed 's/^/    /' "$WORK/joblog"
fi
check "the returned results ($JOB_MAKER)" "check_$JOB_MAKER"
left=$(remote "find . -mindepth 1 -not -path './.ssh*' -not -path './bin*'" 2>&1)
[ -z "$left" ] && ok "--cleanup left nothing in $TUSER's home" ||
	bad "left in $TUSER's home: $(echo "$left" | head -5 | tr '\n' ' ')"

# ---- all taken away ----------------------------------------------------
pid=$SSHD_PID user=$TUSER home=$THOME
teardown
if ! kill -0 "$pid" 2> /dev/null && [ -z "$(ps -o pid= -u "$user" 2> /dev/null)" ]; then
	ok "sshd (pid $pid) stopped, nothing runs as $user"
else
	bad "sshd $pid or a process of $user still runs"
fi
if [ -z "$TUSER" ] && ! getent passwd "$user" > /dev/null && ! getent group "$user" > /dev/null &&
   [ ! -e "$home" ]; then
	ok "user $user, its group and home removed"
else
	bad "user $user: $(getent passwd "$user") $(getent group "$user"), home $(ls -d "$home" 2> /dev/null)"
fi
finish
