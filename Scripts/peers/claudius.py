#!/usr/bin/env python3
"""GemPy's Claudius benchmark with geosketch: its tables, and the measures of
Documentation/implicit-model.md ("How well the models honour the data").

    Scripts/peers/claudius.py tables DIR        # points.csv, points-nofault.csv, orient.csv in DIR
    geosketch import gempy DIR/points.csv DIR/orient.csv --column D,C,B,A --faults Claudius_fault \\
        --bounds 548800,7816600,-11010,552500,7822000,-8400 -o c.json
    Scripts/peers/claudius.py share c.json DIR/points.csv      # horizons honoured, and the profile
    Scripts/peers/claudius.py columns c.json                   # vertical lines with rocks in order

`tables` converts ../shared/data/peers/claudius_gempy as GemPy's script does:
the four horizons' picks as surface points A-D (and the fault's 93 points as
`Claudius_fault`; points-nofault.csv without them), the 25 orientations' poles
turned up (the script's polarity -1), all of formation A.

`share`: of 2,000 contact points sampled (seed 1), the share per horizon with
the horizon's rock 30 m above and another rock 30 m below (`geosketch
query`), and the rocks every 100 m down the vertical line through the D point
at (549876.8, 7819706.9).

`columns`: vertical lines at the centres of a 50 x 50 grid over the model's
box, queried every 10 m from 5 m below its top: the lines whose rocks are not
in age order downwards (A, B, C, D, basement; a rock seen again below an
older one), with the first 40 of them as runs of rocks (`D*42`: 420 m of D).

Standard library only; `--geosketch` names the executable (default
build/bin/geosketch beside this script's source tree), with arguments before
`query` if it has any: the choices of the model compared on the same data,

    Scripts/peers/claudius.py --geosketch "build/bin/QueryModelVariant --unit-gradients --no-monotone-check" columns c.json

"""
import argparse
import csv
import os
import random
import shlex
import subprocess
import sys
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
PEERS = os.path.join(TOP, '..', 'shared', 'data', 'peers', 'claudius_gempy')
ORDER = ['A', 'B', 'C', 'D', 'basement']  # young to old


def query(geosketch, model, lines):
    run = subprocess.run(shlex.split(geosketch) + ['query', model], input='\n'.join(lines) + '\n',
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit('geosketch query %s failed: %s' % (model, run.stderr.strip()))
    return run.stdout.split('\n')


def tables(args):
    rows = []
    for f in 'ABCD':
        with open(os.path.join(args.data, f + 'Points.csv')) as src:
            rows += [(r['X'], r['Y'], r['Z'], f) for r in csv.DictReader(src, delimiter=';')]
    with open(os.path.join(args.data, 'Fault.csv')) as src:
        fault = [(r['X'], r['Y'], r['Z'], 'Claudius_fault') for r in csv.DictReader(src)]
    os.makedirs(args.dir, exist_ok=True)
    for name, content in (('points.csv', rows + fault), ('points-nofault.csv', rows)):
        with open(os.path.join(args.dir, name), 'w') as out:
            out.write('X,Y,Z,formation\n')
            out.writelines(','.join(r) + '\n' for r in content)
    with open(os.path.join(args.data, 'Dips.csv')) as src, open(os.path.join(args.dir, 'orient.csv'), 'w') as out:
        out.write('X,Y,Z,G_x,G_y,G_z,formation\n')
        for r in csv.DictReader(src, delimiter=';'):
            out.write('%s,%s,%s,%r,%r,%r,A\n' % (r['X'], r['Y'], r['Z'], -float(r['OrientX']),
                                                 -float(r['OrientY']), -float(r['OrientZ'])))
    print('%d horizon points, %d fault points, orientations in %s' % (len(rows), len(fault), args.dir))


def share(args):
    with open(args.points) as src:
        rows = [r for r in csv.DictReader(src) if 'fault' not in r['formation'].lower()]
    random.seed(1)
    sample = random.sample(rows, min(args.count, len(rows)))
    lines = []
    for r in sample:
        x, y, z = float(r['X']), float(r['Y']), float(r['Z'])
        lines += ['%r %r %r' % (x, y, z + 30), '%r %r %r' % (x, y, z - 30)]
    profile = [-8500 - 100 * i for i in range(26)]
    lines += ['549876.8 7819706.9 %r' % z for z in profile]
    out = query(args.geosketch, args.model, lines)
    total, honoured = defaultdict(int), defaultdict(int)
    for i, r in enumerate(sample):
        above, below, f = out[2 * i], out[2 * i + 1], r['formation']
        total[f] += 1
        if above == f and below != f and below not in ('-', '?'):
            honoured[f] += 1
    for f in sorted(total):
        print('%s %.1f%% (%d/%d)' % (f, 100.0 * honoured[f] / total[f], honoured[f], total[f]))
    print('profile every 100 m from -8500:', ' '.join(out[2 * len(sample):2 * len(sample) + len(profile)]))


def columns(args):
    import json
    with open(args.model) as src:
        m = json.load(src)['map']
    x0, y0, x1, y1 = m['bounds']
    zs = [m['top'] - 5 - 10 * i for i in range(int((m['top'] - m['bottom'] - 10) / 10))]
    n = args.grid
    cols = [(x0 + (x1 - x0) * (i + 0.5) / n, y0 + (y1 - y0) * (j + 0.5) / n) for i in range(n) for j in range(n)]
    out = query(args.geosketch, args.model, ['%r %r %r' % (x, y, z) for (x, y) in cols for z in zs])
    rank = {r: k for k, r in enumerate(ORDER)}
    bad = []
    for c, (x, y) in enumerate(cols):
        seq = out[c * len(zs):(c + 1) * len(zs)]
        ranks = [rank.get(r, -1) for r in seq]
        if -1 in ranks or any(ranks[k] > ranks[k + 1] for k in range(len(ranks) - 1)):
            runs = []
            for r in seq:
                if runs and runs[-1][0] == r:
                    runs[-1][1] += 1
                else:
                    runs.append([r, 1])
            bad.append((round(x), round(y), ' '.join('%s*%d' % (a, b) for a, b in runs)))
    print('columns %d, in order %d, not in order %d' % (len(cols), len(cols) - len(bad), len(bad)))
    for b in bad[:40]:
        print(*b)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--geosketch', default=os.path.join(TOP, 'build', 'bin', 'geosketch'))
    sub = p.add_subparsers(dest='command', required=True)
    t = sub.add_parser('tables')
    t.add_argument('dir')
    t.add_argument('--data', default=PEERS)
    s = sub.add_parser('share')
    s.add_argument('model')
    s.add_argument('points')
    s.add_argument('--count', type=int, default=2000)
    c = sub.add_parser('columns')
    c.add_argument('model')
    c.add_argument('--grid', type=int, default=50)
    args = p.parse_args()
    {'tables': tables, 'share': share, 'columns': columns}[args.command](args)


if __name__ == '__main__':
    main()
