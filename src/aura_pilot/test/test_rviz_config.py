#!/usr/bin/env python3
"""launch/aura.rviz, the whole system's rviz configuration: it is what tools/make_rviz.py writes,
and it reads back as YAML with every display named (rviz falls back to an empty window on a file
it cannot parse, without a word)."""
import importlib.util
import os
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, '..', '..', '..'))
spec = importlib.util.spec_from_file_location('make_rviz', os.path.join(ROOT, 'tools', 'make_rviz.py'))
make_rviz = importlib.util.module_from_spec(spec)
spec.loader.exec_module(make_rviz)


class RvizConfig(unittest.TestCase):
    def test_the_shipped_file_is_the_generators(self):
        with open(os.path.join(ROOT, 'launch', 'aura.rviz')) as f:
            self.assertEqual(f.read(), make_rviz.text(), 'run tools/make_rviz.py')

    def test_it_reads_back_as_it_was_meant(self):
        self.assertEqual(yaml.safe_load(make_rviz.text()), make_rviz.config())
        displays = make_rviz.config()['Visualization Manager']['Displays']
        self.assertIn('aura/vision/debug_image', [d.get('Image Topic') for d in displays])
        self.assertIn('aura/sum/markers', [d.get('Marker Topic') for d in displays])

    def test_strings_yaml_would_misread_are_quoted(self):
        for s in ('Camera: windows', 'a #b', 'ends:', '-x', '*ref', 'say "hi": now'):
            self.assertEqual(yaml.safe_load('k: %s' % make_rviz.plain(s)), {'k': s}, s)
        self.assertEqual(make_rviz.plain('Meadow map (cartographer)'), 'Meadow map (cartographer)')


if __name__ == '__main__':
    unittest.main()
