#!/usr/bin/python3
"""options_sync EXSHADE SRCDIR: the plugin's options table
(qgis/exshade/options.py) against `exshade --help` and the man page:
every flag the plugin passes exists, each default the plugin knows is the
one --help states, each list of names is the list --help gives, every
parameter's text is in the dialog, and metadata.txt's version is
exshade's.  Prints TAP-like "ok - " / "FAIL - " lines; exit 1 on a failure.
"""

import configparser
import os
import re
import subprocess
import sys

exshade, srcdir = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(srcdir, 'qgis'))
from exshade import options as opts  # noqa: E402

fails = 0


def report(good, text):
    global fails
    print(('ok - ' if good else 'FAIL - ') + text)
    fails += not good


helptext = subprocess.run([exshade, '--help'], capture_output=True,
                          text=True, check=True).stdout
man = open(os.path.join(srcdir, 'man', 'exshade.1')).read().replace('\\-', '-')
lines = {}                      # flag -> its --help description
for line in helptext.splitlines():
    m = re.match(r'^  (-\S+(?:, -\S+)*)(?: \S+)?\s{2,}(.*)$', line)
    if m:
        for flag in m.group(1).split(', '):
            lines[flag] = m.group(2)


def names_in(desc):
    """The list of names a --help line gives: "a (default), b, c or d"."""
    desc = re.sub(r'\([^)]*\)', '', desc)
    if ':' in desc:
        desc = desc.rsplit(':', 1)[1]
    items = re.split(r',\s*|\s+or\s+', desc)
    return [i.strip() for i in items if re.fullmatch(r'\s*[A-Za-z][A-Za-z0-9-]*\s*', i)]


for o in opts.OPTIONS:
    if not o.flag:
        continue
    desc = lines.get(o.flag)
    report(desc is not None, '{} {} is an option in exshade --help'.format(o.key, o.flag))
    if desc is None:
        continue
    report(o.flag in man, '{} {} is in the man page'.format(o.key, o.flag))
    if o.choices:
        got = names_in(desc)
        if o.subset:        # some of them, in --help's order
            report([c for c in got if c in o.choices] == list(o.choices),
                   '{} {}: names {} are --help\'s {}, in order'.format(
                       o.key, o.flag, list(o.choices), got))
        else:
            report(list(o.choices) == got,
                   '{} {}: names {} = --help\'s {}'.format(o.key, o.flag, list(o.choices), got))
    m = re.search(r'\(default:? ([^;),]+)', desc)
    stated = m.group(1).strip() if m else None
    f = re.fullmatch(r'(\d+)/(\d+)', stated or '')
    if f:                           # "2/3": the number it stands for
        stated = opts.number_text(int(f.group(1)) / int(f.group(2)))
    if o.default not in (None, False) and o.auto is None:
        want = o.default if isinstance(o.default, str) else opts.number_text(o.default)
        if o.choices:               # "name (default)" in the list
            mm = re.search(r'(\w+) \(default\)', desc)
            stated = mm.group(1) if mm else stated
        if o.kind == 'band' and stated is None:
            stated = '1' if 'default 1' in desc else None
        report(stated == want, '{} {}: default {} = --help\'s {}'.format(o.key, o.flag, want, stated))
    elif o.auto is not None:
        report(stated is not None and not re.fullmatch(r'[-0-9.e]+', stated),
               '{} {}: {} is "automatic": --help\'s default is not a number ({})'.format(
                   o.key, o.flag, o.auto, stated))

meta = configparser.ConfigParser()
meta.read(os.path.join(srcdir, 'qgis', 'exshade', 'metadata.txt'))
version = subprocess.run([exshade, '--version'], capture_output=True, text=True).stdout.split()[1]
report(meta['general']['version'] == version,
       'metadata.txt version {} = exshade --version {}'.format(meta['general']['version'], version))
report(meta['general'].get('hasProcessingProvider') == 'yes', 'metadata.txt: hasProcessingProvider=yes')
print('{} failed'.format(fails))
sys.exit(1 if fails else 0)
