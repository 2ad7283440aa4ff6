"""Running exshade: its progress onto the feedback bar, cancel, errors.

exshade writes GDAL-style progress on standard error,
"0...10...20...30...40...50...60...70...80...90...100 - done.", one tick
(2.5 %) a character, and its messages as whole lines "exshade: ...",
"exshade: warning: ..." (a warning can come in the middle of the ticks).
StderrReader splits that stream; run() is QGIS's GdalUtils.runGdal with a
process of our own, so that cancel can end exshade with SIGTERM: exshade
then removes its temporary output (it never leaves a partial OUTPUT).

Plain Python except run()'s feedback argument (a QgsFeedback or anything
with isCanceled, setProgress, pushInfo, pushWarning, pushConsoleInfo).
"""

import os
import select
import signal
import subprocess
import time

PREFIX = 'exshade: '


class StderrReader:
    """Feed it chunks of exshade's stderr; it calls progress(percent) and
    message(line) (without the "exshade: " prefix) as they complete."""

    def __init__(self, progress, message):
        self.progress = progress
        self.message = message
        self.pending = ''
        self.ticks = -1          # last tick seen, 0..40
        self.number = ''         # digits of a tick being read

    def feed(self, text):
        self.pending += text
        while self.pending:
            if self.pending.startswith(PREFIX):
                end = self.pending.find('\n')
                if end < 0:
                    return           # the rest of the line is still to come
                self._end_number()
                self.message(self.pending[len(PREFIX):end])
                self.pending = self.pending[end + 1:]
                continue
            at = self.pending.find(PREFIX)
            if at < 0:
                # keep back an end that may be the start of "exshade: "
                at = len(self.pending)
                for k in range(min(len(PREFIX) - 1, at), 0, -1):
                    if self.pending.endswith(PREFIX[:k]):
                        at -= k
                        break
                if at == 0:
                    return
            self._ticks(self.pending[:at])
            self.pending = self.pending[at:]

    def _ticks(self, text):
        for ch in text:
            if ch.isdigit():
                self.number += ch
                continue
            self._end_number()
            if ch == '.':
                self._tick(self.ticks + 1)   # past 40 (" - done."): no change

    def _end_number(self):
        if self.number:
            self._tick(int(self.number) * 4 // 10)
            self.number = ''

    def _tick(self, tick):
        tick = max(0, min(40, tick))
        if tick < self.ticks:    # a render made again from the start
            self.ticks = tick
        if tick != self.ticks or tick == 0:
            self.ticks = tick
            self.progress(tick * 2.5)

    def flush(self):
        """The end of the stream: a last line without its newline."""
        rest, self.pending = self.pending, ''
        if rest.startswith(PREFIX):
            self._end_number()
            self.message(rest[len(PREFIX):].rstrip('\n'))
        else:
            self._ticks(rest)
        self._end_number()


class Cancelled(Exception):
    pass


class Failed(Exception):
    """exshade exited with an error; the text is its own messages."""


def run(command, feedback, output=None, poll=0.1, grace=10.0):
    """Run COMMAND (a list: the program, then its arguments), reporting on
    FEEDBACK.  Returns the warnings; raises Cancelled after a cancel (the
    process ended, nothing left at OUTPUT that was not there before) and
    Failed with exshade's messages when it exits non-zero."""
    leftovers_before = _temporaries(output)
    output_existed = output is not None and os.path.exists(output)
    errors, warnings = [], []

    def message(line):
        if line.startswith('warning: '):
            warnings.append(line)
            feedback.pushWarning(PREFIX + line)
        else:
            errors.append(line)
            feedback.pushConsoleInfo(PREFIX + line)

    reader = StderrReader(feedback.setProgress, message)
    try:
        proc = subprocess.Popen(command, stdin=subprocess.DEVNULL,
                                stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE)
    except OSError as e:
        raise Failed('cannot run {}: {}'.format(command[0], e.strerror))
    fds = {proc.stdout.fileno(): 'out', proc.stderr.fileno(): 'err'}
    out = b''
    cancelled = False
    decoder = _Decoder()
    while fds:
        if not cancelled and feedback.isCanceled():
            cancelled = True
            proc.send_signal(signal.SIGTERM)
            deadline = time.monotonic() + grace
        if cancelled and time.monotonic() > deadline and proc.poll() is None:
            proc.kill()
        ready, _, _ = select.select(list(fds), [], [], poll)
        for fd in ready:
            data = os.read(fd, 65536)
            if not data:
                del fds[fd]
            elif fds[fd] == 'err':
                reader.feed(decoder.decode(data))
            else:
                out += data
    reader.feed(decoder.decode(b'', final=True))
    reader.flush()
    rc = proc.wait()
    proc.stdout.close()
    proc.stderr.close()
    if out.strip():
        feedback.pushConsoleInfo(out.decode('utf-8', 'replace').rstrip())
    if cancelled:
        # exshade removes its temporary on SIGTERM; after a SIGKILL (it
        # did not stop in time) the plugin does.
        for path in _temporaries(output) - leftovers_before:
            _remove(path)
        if output is not None and not output_existed and rc != 0:
            _remove(output)
        raise Cancelled()
    if rc != 0:
        text = '\n'.join(PREFIX + e for e in errors) or \
            'exshade ended with status {}'.format(rc if rc > 0 else
                                                  'signal {}'.format(-rc))
        raise Failed(text)
    return warnings


class _Decoder:
    """UTF-8 across chunk boundaries."""

    def __init__(self):
        import codecs
        self.d = codecs.getincrementaldecoder('utf-8')('replace')

    def decode(self, data, final=False):
        return self.d.decode(data, final)


def _temporaries(output):
    """exshade's temporaries beside OUTPUT (".exshade-" names, and an
    MBTiles file's "OUTPUT.tmp-" ones)."""
    if not output:
        return set()
    folder = os.path.dirname(os.path.abspath(output))
    mbtiles = os.path.basename(output) + '.tmp-'
    try:
        return {os.path.join(folder, n) for n in os.listdir(folder)
                if n.startswith('.exshade-') or n.startswith(mbtiles)}
    except OSError:
        return set()


def _remove(path):
    try:
        os.remove(path)
    except OSError:
        pass
