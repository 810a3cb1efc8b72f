#!/usr/bin/env python3
"""The robot finds where it is (Ch. VII) through the scenario runner: with --localization aura
(the default) the landmark finder and the uncertainty manager place it from its camera,
encoders and map, and the missions of the shipped worlds arrive (the GRC demo is in
test_scenario.py). The indoor hallway into room 205, with the uncertainty manager and the
landmark finder killed on the way; the Table 6 hall corner to corner, a long route on which the
encoders alone end metres off; a lamppost the world moved from its mapped place and a camera
covered for a minute, which the robot must refuse and ride out. The hallway runs twice, the
second time under load, to the same true pose."""
import csv
import os
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, '..', '..', '..'))
sys.path.insert(0, HERE)
from scenario_run import run_scenario  # noqa: E402
WORLDS = os.path.join(ROOT, 'src', 'aura_drv_sim', 'worlds')
HALL = os.path.join(WORLDS, 'lgrc_hallway.yaml')
TABLE6 = os.path.join(WORLDS, 'table6.yaml')
MOVED = os.path.join(HERE, 'data', 'w_grc_lamppost_moved_camera_covered.yaml')
FIELDS = ('localization_error_m', 'heading_error_deg', 'sum_containment', 'sum_area_m2', 'landmark_fixes',
          'landmark_rejections', 'lost_events')


def run(world, *args):
    return run_scenario(world, args, prefix='aura_localization_')


class Localization(unittest.TestCase):
    def assertLocalized(self, r, out):
        self.assertEqual(r['localization'], 'aura')
        for k in FIELDS:
            self.assertIn(k, r)
        self.assertGreater(r['landmark_fixes'], 100, 'the landmarks were seen (%s)' % out)
        self.assertLessEqual(r['localization_error_m']['p95'], 0.5, out)
        self.assertGreaterEqual(r['sum_containment'], 0.95, 'the map held the true pose (%s)' % out)
        # localization.csv holds the very samples the figures were taken from.
        with open(os.path.join(out, 'localization.csv')) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), r['localization_samples'])
        err = sorted(float(row['error_m']) for row in rows)
        self.assertAlmostEqual(err[-1], r['localization_error_m']['max'], places=3)
        held = [int(row['held']) for row in rows if row['held']]
        self.assertAlmostEqual(sum(held) / len(held), r['sum_containment'], places=3)

    def assertNoWaitGivenUp(self, out):
        with open(os.path.join(out, 'ros.log')) as f:
            gave_up = [line.strip() for line in f if 'no longer wait' in line]
        self.assertEqual(gave_up, [], out)

    # Killed (SIGKILL) mid-mission: the uncertainty manager takes up the map and pose it kept,
    # not the start pose latched on initialpose; the landmark finder, the pilot's latched SIs.
    HALL_KILLS = ('--kill', 'uncertainty_manager@100', '--kill', 'landmark_finder@150')

    def test_the_hallway_into_room_205_and_again_under_load_to_the_same_pose(self):
        # Lockstep end to end with the landmark finder and the uncertainty manager in it, each
        # killed once: the mission twice, the second time with both cores kept busy, to the same
        # true pose.
        rc1, r1, out1 = run(HALL, '--timeout', '2000', *self.HALL_KILLS)
        self.assertEqual(rc1, 0, '%s; see %s' % (r1['reason'], out1))
        self.assertEqual(r1['collisions'], 0)
        self.assertLess(r1['final_error_m'], 0.5)
        self.assertLocalized(r1, out1)
        self.assertEqual([(k['node'], k['at_s']) for k in r1['kills']],
                         [('/uncertainty_manager', 100.0), ('/landmark_finder', 150.0)], out1)
        for k in r1['kills']:
            self.assertNotIn('not_back', k, out1)
            self.assertNotEqual(k['pid_before'], k['pid_after'])
        self.assertEqual(r1['lost_events'], 0, 'a respawned manager is not lost (%s)' % out1)
        # Killed at rest, each node had done its part of the instant: nobody waits in vain for
        # what the dead node owed (a frame the finder had not taken in, a map never sent).
        self.assertNoWaitGivenUp(out1)
        hogs = [subprocess.Popen(['/usr/bin/python3', '-c', 'while True: pass']) for _ in range(2)]
        try:
            rc2, r2, out2 = run(HALL, '--timeout', '2000', *self.HALL_KILLS)
        finally:
            for h in hogs:
                h.kill()
                h.wait()
        self.assertNoWaitGivenUp(out2)
        for k in ('success', 'sim_time_s', 'path_length_m', 'final_error_m', 'fingerprint', 'landmark_fixes',
                  'localization_error_m', 'sum_area_m2'):
            self.assertEqual(r1[k], r2[k], '%s: %s quiet, %s under load (see %s, %s)' % (k, r1[k], r2[k], out1, out2))

    def test_the_long_route_arrives_where_odometry_alone_ends_metres_off(self):
        rc, r, out = run(TABLE6, '--timeout', '4000')
        self.assertEqual(rc, 0, '%s; see %s' % (r['reason'], out))
        self.assertEqual(r['collisions'], 0)
        self.assertGreater(r['path_length_m'], 150.0, 'corner to corner of the 400 ft hall')
        self.assertLess(r['final_error_m'], 1.0)
        self.assertLocalized(r, out)
        # The encoders alone, along the very path driven, would have put the robot metres off.
        self.assertGreater(r['odometry_final_error_m'], 3.0, out)

    def test_a_moved_lamppost_is_refused_and_a_covered_camera_ridden_out(self):
        rc, r, out = run(MOVED, '--timeout', '2000')
        self.assertEqual(rc, 0, '%s; see %s' % (r['reason'], out))
        self.assertEqual(r['collisions'], 0)
        self.assertLess(r['final_error_m'], 1.0)
        # The camera frozen from 180 s to 220 s: its stale frames, bit for bit the same, are refused
        # by the landmark finder. Taken, their lines pull the heading toward where the robot was
        # (a heading error p95 of 2.5 degrees and some 170 contradictions where refused: 0.7 and 4).
        with open(os.path.join(out, 'ros.log')) as f:
            refused = [float(line.split('the frame of t=')[1].split(' s')[0]) for line in f if 'repeats the one before' in line]
        self.assertTrue(any(180.0 <= t < 220.0 for t in refused), 'frozen frames refused (%s)' % out)
        self.assertLess(r['heading_error_deg']['p95'], 1.5, out)
        self.assertLess(r['landmark_rejections'], 50, out)
        # Taken for where the map has it, the lamppost the sidewalk passes a few feet from pulls the
        # pose a metre aside and out of the map; refused, the pose holds.
        self.assertLocalized(r, out)
        self.assertGreaterEqual(r['lost_events'], 1, 'blind, the robot no longer sees what it expects')
        with open(os.path.join(out, 'decisions.txt')) as f:
            decisions = f.read()
        self.assertIn('lost on leg', decisions, 'the leg waited while the robot looked about')
        self.assertIn('found again', decisions)


if __name__ == '__main__':
    unittest.main()
