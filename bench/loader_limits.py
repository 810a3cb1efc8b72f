#!/usr/bin/env python3
"""The loader and the meadow builder on large maps: wall time and peak memory of
`aura_map_tool validate` (load, every rule, then the meadow map) and of `aura_meadows` (the
build alone), on generated maps of N square obstacles in a grid, up to the largest map the
loader accepts (map_file.h's kMaxVertices: 4,999 boxes and the border) and one past it.

  bench/loader_limits.py [--obstacles N ...] [--timeout S] [--out DIR]

Each map: a square border of side 40 * sqrt(N) ft, N 4 ft boxes at 40 ft spacing, written in
feet with the layout the shipped maps use. Prints one line per map and writes DIR/limits.json.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
TOOL = os.path.join(ROOT, 'devel', 'lib', 'aura_cartographer', 'aura_map_tool')
MEADOWS = os.path.join(ROOT, 'devel', 'lib', 'aura_cartographer', 'aura_meadows')


def write_map(path, n):
    side = int(math.ceil(math.sqrt(n)))
    size = 40 * side
    with open(path, 'w') as f:
        f.write('name: grid_%d\nunits: feet\nborder: [[0, 0], [%d, 0], [%d, %d], [0, %d]]\n'
                'terrain: {default: concrete}\nobstacles:\n' % (n, size, size, size, size))
        for i in range(n):
            x, y = 18 + 40 * (i % side), 18 + 40 * (i // side)
            f.write('  - {name: box_%d, polygon: [[%d, %d], [%d, %d], [%d, %d], [%d, %d]], height: 3}\n'
                    % (i, x, y, x + 4, y, x + 4, y + 4, x, y + 4))
    return os.path.getsize(path)


def measure(cmd, timeout):
    """(exit code, wall s, peak RSS MB) of cmd, through /usr/bin/time; None figures on timeout."""
    try:
        p = subprocess.run(['/usr/bin/time', '-f', '%e %M'] + cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, None, None
    wall, rss = p.stderr.strip().splitlines()[-1].split()
    return p.returncode, float(wall), int(rss) / 1024.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--obstacles', type=int, nargs='+', default=[1000, 2000, 4000, 4999, 5001])
    ap.add_argument('--timeout', type=float, default=1800.0)
    ap.add_argument('--out', default=tempfile.mkdtemp(prefix='aura_limits_'))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for n in a.obstacles:
        path = os.path.join(a.out, 'grid_%d.yaml' % n)
        size = write_map(path, n)
        rc, wall, rss = measure([TOOL, 'validate', path], a.timeout)
        row = {'obstacles': n, 'bytes': size, 'validate_rc': rc, 'validate_s': wall, 'validate_peak_mb': rss}
        if rc == 0:
            rc2, wall2, rss2 = measure([MEADOWS, path], a.timeout)
            row.update({'meadows_rc': rc2, 'meadows_s': wall2, 'meadows_peak_mb': rss2})
        rows.append(row)
        print(json.dumps(row), flush=True)
    with open(os.path.join(a.out, 'limits.json'), 'w') as f:
        json.dump(rows, f, indent=1)
    print('wrote %s/limits.json' % a.out)


if __name__ == '__main__':
    sys.exit(main())
