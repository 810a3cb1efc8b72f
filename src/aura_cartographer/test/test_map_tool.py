#!/usr/bin/env python3
"""The Python face of the map loader: valid files load, refused ones name file, entry and rule."""
import glob
import os
import tempfile
import unittest

from aura_cartographer import map_file

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))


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
        with tempfile.NamedTemporaryFile('w', suffix='.yaml', delete=False) as f:
            f.write('units: feet\nborder: [[0, 0], [10, 0], [10, 10], [0, 10]]\n'
                    'obstacles:\n  - {name: box, polygon: [[20, 20], [30, 20], [30, 30]], height: 1}\n')
            path = f.name
        try:
            with self.assertRaises(map_file.MapError) as ctx:
                map_file.load(path)
            problems = ctx.exception.problems
            self.assertEqual(len(problems), 1, problems)
            self.assertIn(path, problems[0])
            self.assertIn("obstacles 'box'", problems[0])
            self.assertIn('not fully inside the border', problems[0])
            self.assertEqual(map_file.validate(path), problems)
        finally:
            os.unlink(path)

    def test_missing_file(self):
        self.assertTrue(map_file.validate('/nonexistent/map.yaml'))


if __name__ == '__main__':
    unittest.main()
