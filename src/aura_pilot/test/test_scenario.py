#!/usr/bin/env python3
"""The whole system through the scenario runner (`./aura scenario`, interfaces.md section 3): it
brings everything up headless in simulated time (lockstep), sends the goal, and writes result.json
(every field of the contract) and trajectory.png; it exits 0 only on success. Three missions: a
yard cut in two by a lawn, crossed (transition zones); the same goal with grass impassable
(refused with the reason, at once); and the pilot's yard, round a building and past a cone no map
holds that traps the reactive layer, so that the pilot's local path reorientation (or a global
replan) is what gets the robot to the goal, leg by leg, without contact."""
import json
import os
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, '..', '..', '..'))
RUNNER = os.path.join(ROOT, 'tools', 'scenario.py')
MOAT = os.path.join(HERE, 'data', 'w_grass_moat.yaml')
YARD = os.path.join(HERE, 'data', 'w_pilot_yard.yaml')
FIELDS = ('success', 'reason', 'sim_time_s', 'wall_time_s', 'path_length_m', 'collisions', 'min_clearance_m', 'replans',
          'legs_completed', 'final_error_m')


def run(world, *args):
    out = tempfile.mkdtemp(prefix='aura_scenario_')
    p = subprocess.run(['/usr/bin/python3', RUNNER, world, '--out', out, '--quiet'] + list(args),
                       capture_output=True, text=True, timeout=1800)
    path = os.path.join(out, 'result.json')
    if not os.path.exists(path):
        raise AssertionError('no result.json (exit %d)\n%s\n%s' % (p.returncode, p.stdout, p.stderr))
    with open(path) as f:
        return p.returncode, json.load(f), out


class Scenario(unittest.TestCase):
    def test_grass_impassable_fails_with_the_reason(self):
        rc, r, out = run(MOAT, '--impassable', 'grass')
        self.assertNotEqual(rc, 0)
        for k in FIELDS:
            self.assertIn(k, r)
        self.assertFalse(r['success'])
        self.assertIn('grass', r['reason'])
        self.assertEqual(r['collisions'], 0)
        self.assertLess(r['path_length_m'], 0.5, 'it never set off')
        self.assertNotIn('plot_error', r)
        self.assertTrue(os.path.getsize(os.path.join(out, 'trajectory.png')) > 10000)

    def test_the_lawn_is_crossed_to_the_goal(self):
        rc, r, out = run(MOAT, '--timeout', '900')
        self.assertEqual(rc, 0, r['reason'])
        self.assertTrue(r['success'])
        self.assertEqual(r['collisions'], 0)
        self.assertGreaterEqual(r['legs_completed'], 1)
        self.assertLess(r['final_error_m'], 0.5)
        self.assertGreater(r['path_length_m'], 12.0)  # 42 ft from start to goal
        self.assertGreater(r['min_clearance_m'], 0.0)
        self.assertGreater(r['sim_time_s'], 60.0)
        self.assertNotIn('plot_error', r)
        self.assertTrue(os.path.getsize(os.path.join(out, 'trajectory.png')) > 10000)
        with open(os.path.join(out, 'decisions.txt')) as f:
            decisions = f.read()
        self.assertIn('transition zone', decisions, 'the pilot saw the concrete/grass crossings')

    def test_the_pilot_gets_round_the_building_and_the_cone(self):
        rc, r, out = run(YARD, '--timeout', '2500', '--seed', '5')
        self.assertEqual(rc, 0, '%s; see %s' % (r['reason'], out))
        self.assertEqual(r['collisions'], 0)
        self.assertGreaterEqual(r['legs_completed'], 2, 'leg by leg')
        self.assertLess(r['final_error_m'], 0.5)
        self.assertGreater(r['min_clearance_m'], 0.0)
        with open(os.path.join(out, 'decisions.txt')) as f:
            decisions = f.read().splitlines()
        legs = [d for d in decisions if '; rules: ' in d]
        self.assertTrue(any('schemas: avoid, to_goal, path' in d for d in legs), 'a stay-on-path leg on the concrete way')
        self.assertTrue(all('avoid' in d.split('; schemas: ')[-1] for d in legs), 'avoid-static-obstacle on every leg')
        # The cone traps the fields: the pilot either detours locally or fails the leg upward.
        self.assertTrue(r['local_reorientations'] + r['replans'] >= 1, 'nothing noticed the trap')
        self.assertEqual(len(r['leg_failures']), r['replans'], 'every failed leg was replanned')


if __name__ == '__main__':
    unittest.main()
