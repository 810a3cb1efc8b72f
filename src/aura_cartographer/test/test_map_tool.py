#!/usr/bin/env python3
"""The Python face of the map loader: valid files load, refused ones name file, entry and rule."""
import contextlib
import glob
import os
import subprocess
import tempfile
import unittest

from aura_cartographer import map_file

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))


@contextlib.contextmanager
def temp_map(text):
    """A map file holding `text`, removed afterwards."""
    with tempfile.NamedTemporaryFile('w', suffix='.yaml', delete=False) as f:
        f.write(text)
    try:
        yield f.name
    finally:
        os.unlink(f.name)


class MapToolTest(unittest.TestCase):
    def test_every_shipped_map_and_world_loads(self):
        files = sorted(glob.glob(os.path.join(ROOT, 'maps', '*.yaml')) +
                       glob.glob(os.path.join(ROOT, 'src', 'aura_drv_sim', 'worlds', '*.yaml')))
        self.assertGreaterEqual(len(files), 6)
        for f in files:
            d = map_file.load(f)
            self.assertEqual(d['units'], 'meters')
            self.assertIn(d['kind'], ('map', 'world'))

    def test_feet_are_converted_once(self):
        d = map_file.load(os.path.join(ROOT, 'maps', 'umass_grc_outdoor.yaml'))
        self.assertEqual(d['file_units'], 'feet')
        xs = [p[0] for p in d['border']]
        # The GRC map is about 320 ft = 97.5 m wide (Fig. 36, L1890).
        self.assertAlmostEqual(max(xs) - min(xs), 320 * 0.3048, delta=1.0)

    def test_refused_file_names_file_entry_and_rule(self):
        with temp_map('units: feet\nborder: [[0, 0], [10, 0], [10, 10], [0, 10]]\n'
                      'obstacles:\n  - {name: box, polygon: [[20, 20], [30, 20], [30, 30]], height: 1}\n') as path:
            with self.assertRaises(map_file.MapError) as ctx:
                map_file.load(path)
            problems = ctx.exception.problems
            self.assertEqual(len(problems), 1, problems)
            self.assertIn(path, problems[0])
            self.assertIn("obstacles 'box'", problems[0])
            self.assertIn('not fully inside the border', problems[0])
            self.assertEqual(map_file.validate(path), problems)

    def test_missing_file(self):
        self.assertTrue(map_file.validate('/nonexistent/map.yaml'))

    def validate_says(self, path):
        res = subprocess.run([map_file.find_tool(), 'validate', path], capture_output=True, text=True, timeout=60)
        return res.returncode, res.stdout

    def test_what_is_not_a_map_file_is_refused_before_it_is_read(self):
        d = tempfile.mkdtemp()
        big = os.path.join(d, 'big.yaml')
        with open(big, 'w') as f:
            f.write('name: big\nunits: feet\nborder: [[0, 0], [100, 0], [100, 100], [0, 100]]\n')
            f.write('#' + 'x' * (11 * 1000 * 1000) + '\n')
        for path, rule in (('/dev/zero', 'not a regular file'), (d, 'is a directory'), (big, 'MB are refused')):
            rc, out = self.validate_says(path)
            self.assertEqual(rc, 1, out)
            self.assertIn(path, out)
            self.assertIn(rule, out)
            with self.assertRaises(map_file.MapError):
                map_file.load(path)

    def test_a_map_of_too_many_vertices_is_refused_before_its_geometry_is_checked(self):
        # 5,001 boxes in a grid: 20,008 vertices with the border, over the limit of 20,000.
        boxes = ''.join('  - {name: b%d, polygon: [[%d, %d], [%d, %d], [%d, %d], [%d, %d]], height: 3}\n'
                        % (i, x, y, x + 4, y, x + 4, y + 4, x, y + 4)
                        for i, (x, y) in enumerate((18 + 40 * (k % 71), 18 + 40 * (k // 71)) for k in range(5001)))
        with temp_map('name: crowd\nunits: feet\nborder: [[0, 0], [2840, 0], [2840, 2840], [0, 2840]]\n'
                      'terrain: {default: concrete}\nobstacles:\n' + boxes) as path:
            rc, out = self.validate_says(path)
            self.assertEqual(rc, 1, out)
            self.assertIn('20008 polygon vertices; maps of more than 20000 are refused', out)

    def test_a_map_with_no_room_for_the_robot_is_refused_as_the_cartographer_would(self):
        # A 2 x 2 ft room: valid geometry, but a 3 ft robot fits nowhere in it.
        with temp_map('name: closet\nunits: feet\nborder: [[0, 0], [2, 0], [2, 2], [0, 2]]\n'
                      'terrain: {default: concrete}\n') as path:
            rc, out = self.validate_says(path)
            self.assertEqual(rc, 1, out)
            self.assertIn('cannot build the meadow map', out)


if __name__ == '__main__':
    unittest.main()
