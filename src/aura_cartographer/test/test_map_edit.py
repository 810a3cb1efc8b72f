#!/usr/bin/env python3
"""The feature editor (aura_map_edit): every change is validated and the meadows rebuilt before
anything is written; a refused change leaves the file byte for byte as it was."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, '..', '..', '..'))
DEVEL = os.path.join(ROOT, 'devel', 'lib', 'aura_cartographer')


def tool(name, *args):
    p = subprocess.run([os.path.join(DEVEL, name)] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


def meadows(path):
    fd, out = tempfile.mkstemp(suffix='.json')
    os.close(fd)
    rc, _, err = tool('aura_meadows', path, '--json', out)
    assert rc == 0, err
    data = json.load(open(out))
    os.unlink(out)
    return data


class MapEditTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.map = os.path.join(self.dir, 'table6.yaml')
        shutil.copy(os.path.join(ROOT, 'maps', 'table6_indoor.yaml'), self.map)

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_add_move_delete_an_obstacle_rebuilds_the_meadows(self):
        before = meadows(self.map)
        big = max(before['meadows'], key=lambda m: abs(sum(a[0] * b[1] - b[0] * a[1] for a, b in
                                                          zip(m['polygon'], m['polygon'][1:] + m['polygon'][:1]))))
        cx = sum(p[0] for p in big['polygon']) / len(big['polygon']) / 0.3048  # the file is in feet
        cy = sum(p[1] for p in big['polygon']) / len(big['polygon']) / 0.3048
        box = ['%.2f,%.2f' % (cx + dx, cy + dy) for dx, dy in ((-2, -2), (2, -2), (2, 2), (-2, 2))]
        rc, out, err = tool('aura_map_edit', self.map, 'add-obstacle', 'crate', '3', *box)
        self.assertEqual(rc, 0, err)
        self.assertIn("added obstacle 'crate'", out)
        added = meadows(self.map)
        self.assertGreater(added['stats']['bridges'], before['stats']['bridges'])
        rc, out, err = tool('aura_map_edit', self.map, 'move-obstacle', 'crate', '1.5', '0')
        self.assertEqual(rc, 0, err)
        rc, out, err = tool('aura_map_edit', self.map, 'delete-obstacle', 'crate')
        self.assertEqual(rc, 0, err)
        after = meadows(self.map)
        self.assertEqual(after['stats']['meadows'], before['stats']['meadows'])
        self.assertAlmostEqual(after['stats']['free_area_m2'], before['stats']['free_area_m2'], places=3)

    def test_the_file_keeps_its_units(self):
        rc, out, err = tool('aura_map_edit', self.map, 'set-traversability', 'tile', '1.0')
        self.assertEqual(rc, 0, err)
        self.assertIn('units: feet', open(self.map).read())

    def test_landmarks_places_regions_and_traversability(self):
        data = meadows(self.map)
        m = data['meadows'][0]
        x = sum(p[0] for p in m['polygon']) / len(m['polygon']) / 0.3048
        y = sum(p[1] for p in m['polygon']) / len(m['polygon']) / 0.3048
        for args in (['add-landmark', 'pole', 'lamppost', '%.2f' % x, '%.2f' % y, '12'],
                     ['add-place', 'spot', '%.2f' % x, '%.2f' % y],
                     ['move-place', 'spot', '0.5', '0'],
                     ['set-traversability', 'tile', '1.1'],
                     ['delete-landmark', 'pole'],
                     ['delete-place', 'spot']):
            rc, out, err = tool('aura_map_edit', self.map, *args)
            self.assertEqual(rc, 0, '%s: %s' % (args, err))

    def test_a_refused_edit_writes_nothing_and_says_why(self):
        original = open(self.map, 'rb').read()
        cases = [
            (['add-obstacle', 'huge', '3', '-100,-100', '900,-100', '900,900'], 'inside the border'),
            (['move-obstacle', 'nobody', '1', '1'], "no obstacle named 'nobody'"),
            (['add-obstacle', 'thin', '3', '1,1', '2,2'], 'needs 5 arguments'),
            (['add-obstacle', 'thin', '3', '1,1', '2,2', '3,3'], 'invalid'),
            (['add-place', 'p', 'x', '3'], "x must be a number, not 'x'"),
            (['add-place', 'p', 'nan', '3'], "x must be a finite number, not 'nan'"),
            (['frobnicate'], 'unknown command'),
        ]
        for args, why in cases:
            rc, out, err = tool('aura_map_edit', self.map, *args)
            self.assertNotEqual(rc, 0, args)
            self.assertIn(why, err, args)
            self.assertEqual(open(self.map, 'rb').read(), original, 'nothing written for %s' % args)
        rc, out, err = tool('aura_map_edit', self.map, '--dry-run', 'delete-obstacle', 'pillar_1')
        self.assertEqual(rc, 0, err)
        self.assertIn('dry run', out)
        self.assertEqual(open(self.map, 'rb').read(), original, 'a dry run writes nothing')


if __name__ == '__main__':
    unittest.main()
