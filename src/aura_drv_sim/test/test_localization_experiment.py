#!/usr/bin/env python3
"""Ch. VIII §4 reproduced (aura_localization_experiment on worlds/ee_localization.yaml): four
images along the sidewalk near East Engineering, the start known to +-1 ft, a landmark reducing
the uncertainty map at each (the lamppost, the telephone pole, the lamppost, the building corner,
all as Class I). As in the text, the heading wedge shrinks appreciably at each image (AS-11:
by a quarter at least) while the position polygon's area hardly changes until the corner; the
map holds the true pose throughout; the windows of all three landmarks at the third image are
no larger pruned than unpruned (Fig. 104). The Ch. VII simulations: without recognition the
map only grows (Fig. 79); with it, the building edge and the lamppost prune it (Fig. 80). And
./aura camera's files (interfaces.md section 3)."""
import json
import os
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, '..', '..', '..'))
TOOL = os.path.join(ROOT, 'devel', 'lib', 'aura_drv_sim', 'aura_localization_experiment')
CAMERA = os.path.join(ROOT, 'devel', 'lib', 'aura_drv_sim', 'aura_camera')
GRC = os.path.join(ROOT, 'src', 'aura_drv_sim', 'worlds', 'grc_mission.yaml')


class LocalizationExperiment(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix='aura_ch8_')
        p = subprocess.run([TOOL, '--out', cls.out, '--seed', '3'], capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stdout + p.stderr
        cls.printed = p.stdout
        with open(os.path.join(cls.out, 'experiment.json')) as f:
            cls.e = json.load(f)

    def test_each_image_reduces_mainly_the_heading(self):
        images = self.e['images']
        self.assertEqual([im['landmark'] for im in images], ['LAMPPOST_109', 'TELEPHONE_POLE_1', 'LAMPPOST_109', 'EE_SW'])
        for im in images:
            self.assertTrue(im['found'], im)
            self.assertEqual(im['outcome'], 'reduced', im)
            self.assertTrue(im['contains_truth_before'] and im['contains_truth_after'], im)
            b, a = im['before'], im['after']
            self.assertLessEqual(a['cw'] + a['ccw'], 0.75 * (b['cw'] + b['ccw']), 'image %d: the wedge shrinks by a quarter' % im['image'])
            self.assertLessEqual(a['area_ft2'], b['area_ft2'] + 1e-9)
        # The lamppost and the pole, nearly ahead, leave the area as it was (the text's outcome);
        # the corner, off to the side, trims the polygon too.
        for im in images[:3]:
            self.assertAlmostEqual(im['after']['area_ft2'], im['before']['area_ft2'], delta=0.05 * im['before']['area_ft2'])

    def test_pruned_windows_are_no_larger(self):
        win = next(im['windows'] for im in self.e['images'] if 'windows' in im)
        self.assertEqual(len(win), 3)
        for w in win:
            self.assertGreater(w['area_before_px'], 0)
            self.assertLessEqual(w['area_after_px'], w['area_before_px'] + 1e-6, w)
        self.assertTrue(any(w['area_after_px'] < w['area_before_px'] for w in win))

    def test_chapter7_growth_without_and_with_recognition(self):
        moves = self.e['chapter7']['moves']
        without = [m['without']['area_ft2'] for m in moves]
        self.assertEqual(without, sorted(without), 'Fig. 79: the map only grows')
        self.assertGreater(without[-1], 100 * without[0])
        for m in moves:
            self.assertLessEqual(m['with_after']['area_ft2'], m['without']['area_ft2'] + 1e-6)
            if m['landmark']:
                # A recognition reduces the map: its area, its wedge or both (a bearing with a wide
                # wedge may narrow the wedge alone, Fig. 73c, L3249).
                b, a = m['with_before'], m['with_after']
                self.assertTrue(a['area_ft2'] < b['area_ft2'] or a['cw'] + a['ccw'] < b['cw'] + b['ccw'], m['landmark'])
                self.assertLessEqual(a['cw'] + a['ccw'], b['cw'] + b['ccw'] + 1e-9, m['landmark'])
        self.assertLess(moves[-1]['with_after']['area_ft2'], 0.5 * without[-1], 'Fig. 80: recognition keeps it small')

    def test_aura_camera_writes_the_frame_the_model_and_the_lines(self):
        out = tempfile.mkdtemp(prefix='aura_camera_')
        p = subprocess.run([CAMERA, GRC, '--pose', '150', '110', '-10', '--out', out], capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(out, 'camera.json')) as f:
            cam = json.load(f)
        for k in ('width', 'height', 'K', 'x', 'y', 'z', 'yaw', 'pitch', 'roll'):
            self.assertIn(k, cam)
        self.assertEqual((cam['width'], cam['height']), (256, 256))
        self.assertEqual(len(cam['K']), 3)
        self.assertAlmostEqual(cam['pitch'], 0.174533, places=4)
        self.assertAlmostEqual(cam['yaw'], -0.174533, places=4)
        self.assertAlmostEqual(cam['z'], 1.18872, places=4)
        with open(os.path.join(out, 'lines.json')) as f:
            lines = json.load(f)
        self.assertGreater(len(lines), 5)
        self.assertTrue(all(len(l) == 5 and 0 <= l[0] <= 256 and 0 <= l[1] <= 256 for l in lines))
        self.assertGreater(os.path.getsize(os.path.join(out, 'frame.png')), 10000)
        p = subprocess.run([CAMERA, GRC, '--pose', '150', 'x', '0'], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("Y must be a number, not 'x'", p.stderr)


if __name__ == '__main__':
    unittest.main()
