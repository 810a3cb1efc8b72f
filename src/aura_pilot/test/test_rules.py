#!/usr/bin/env python3
"""The pilot's rule base: the shipped rules choose the text's schemas for every kind of leg, and a
bad rule base is refused whole naming the file, the rule and the field."""
import os
import unittest

from aura_pilot import rules

RULES = os.path.join(os.path.dirname(__file__), '..', 'config', 'pilot_rules.yaml')


def leg(terrain='concrete', width=1.8, length=10.0, tz=False):
    return {'start': (0.0, 0.0), 'end': (length, 0.0), 'terrain': terrain, 'width': width, 'length': length,
            'crosses_transition_zone': tz}


class ShippedRules(unittest.TestCase):
    def setUp(self):
        self.rb = rules.load(RULES)

    def choose(self, l, index=0, count=3, seen=0):
        sis, fired = self.rb.choose(self.rb.facts(l, index, count, seen))
        return {s['id']: s for s in sis}, fired

    def test_avoid_is_always_chosen(self):
        for t in ('concrete', 'gravel', 'tile', 'grass', 'parking', 'unknown_terrain'):
            for tz in (False, True):
                sis, _ = self.choose(leg(t, tz=tz))
                self.assertEqual(sis['avoid']['schema'], 'avoid_static_obstacle', t)
                self.assertIn('to_goal', sis)
                # Fig. 51: evasive action within 5 ft of any dynamic obstacle, threshold 40% (L2288),
                # out of doors.
                if t == 'tile':
                    self.assertNotIn('avoid_moving', sis)
                    continue
                self.assertEqual(sis['avoid_moving']['schema'], 'avoid_moving_obstacle', t)
                self.assertEqual(sis['avoid_moving']['perceptual_schema'], 'find_obstacle')
                self.assertAlmostEqual(sis['avoid_moving']['certainty_threshold'], 0.4)
                self.assertAlmostEqual(sis['avoid_moving']['params']['sphere_of_influence'], 5 * 0.3048)

    def test_a_route_to_a_door_ends_with_the_door_entry_avoid(self):
        l = leg('concrete', width=9.0)
        last, _ = self.rb.choose(self.rb.facts(l, 2, 3, 0, goal_kind='door'))
        ids = {s['id']: s for s in last}
        self.assertAlmostEqual(ids['avoid']['params']['sphere_of_influence'], 2.5 * 0.3048)  # L3611
        self.assertAlmostEqual(ids['avoid']['params']['gain'], 0.7)
        other, _ = self.rb.choose(self.rb.facts(l, 2, 3, 0, goal_kind='place'))
        self.assertAlmostEqual({s['id']: s for s in other}['avoid']['params']['sphere_of_influence'], 3 * 0.3048)
        mid, _ = self.rb.choose(self.rb.facts(l, 1, 3, 0, goal_kind='door'))
        self.assertAlmostEqual({s['id']: s for s in mid}['avoid']['params']['sphere_of_influence'], 3 * 0.3048)
        f = self.rb.facts(l, 1, 3, 0, landmarks_near=2)
        self.assertEqual(f['landmarks_near'], 2)

    def test_a_stall_adds_noise(self):
        # Fig. 50 (L2265-2272): the noise SI for a robot stalled on a plateau, on any leg, even
        # the goal approach that otherwise has none.
        l = leg('concrete', width=2.0)
        sis, _ = self.rb.choose(self.rb.facts(l, 2, 3, 0))
        self.assertNotIn('noise', sis and {s['id'] for s in sis})
        stalled, fired = self.rb.choose(self.rb.facts(l, 2, 3, 0, stalled=True))
        ids = {s['id'] for s in stalled}
        self.assertIn('noise', ids)
        self.assertTrue(any('Fig. 50' in f for f in fired), fired)
        self.assertEqual(ids - {'noise'}, {s['id'] for s in sis})

    def test_sidewalk_yields_hall_does_not(self):
        side, _ = self.choose(leg('concrete', width=2.0))
        self.assertEqual(side['path']['schema'], 'stay_on_path')
        self.assertEqual(side['path']['params']['yield'], 1.0)
        self.assertAlmostEqual(side['path']['params']['width'], 2.0)
        gravel, _ = self.choose(leg('gravel', width=1.5))
        self.assertEqual(gravel['path']['params']['yield'], 1.0)  # leg 3's stay-on-path (L1098)
        hall, _ = self.choose(leg('tile', width=2.4))
        self.assertEqual(hall['path']['params']['yield'], 0.0)
        self.assertNotIn('noise', hall)
        self.assertAlmostEqual(hall['avoid']['params']['sphere_of_influence'], 2.5 * 0.3048)  # Ch. VIII 2.3

    def test_open_terrain_has_noise_and_no_path(self):
        sis, _ = self.choose(leg('grass', width=20.0))
        self.assertIn('noise', sis)
        self.assertNotIn('path', sis)

    def test_a_wide_way_is_open_ground(self):
        for t in ('concrete', 'tile', 'gravel'):
            sis, fired = self.choose(leg(t, width=9.0))
            self.assertNotIn('path', sis, t)
            self.assertIn('noise', sis, t)
            self.assertTrue(any('open ground' in f for f in fired), fired)

    def test_transition_zone_goes_straight_across(self):
        sis, fired = self.choose(leg('concrete|gravel', tz=True))
        self.assertNotIn('path', sis)
        self.assertTrue(any('transition' in f for f in fired))

    def test_doorway_takes_the_door_entry_avoid(self):
        sis, _ = self.choose(leg('tile', width=1.5))
        self.assertAlmostEqual(sis['avoid']['params']['sphere_of_influence'], 0.762)  # 2.5 ft, L3611
        self.assertAlmostEqual(sis['avoid']['params']['gain'], 0.7)

    def test_goal_approach(self):
        sis, _ = self.choose(leg('grass'), index=2, count=3)
        self.assertAlmostEqual(sis['to_goal']['params']['arrive'], 0.1524)
        self.assertNotIn('noise', sis)
        mid, _ = self.choose(leg('grass'), index=1, count=3)
        self.assertAlmostEqual(mid['to_goal']['params']['arrive'], 0.3048)

    def test_obstacles_in_stm_bind_avoid_to_find_obstacle(self):
        none, _ = self.choose(leg(), seen=0)
        self.assertNotIn('avoid_tracked', none)
        seen, _ = self.choose(leg(), seen=2)
        self.assertEqual(seen['avoid_tracked']['perceptual_schema'], 'find_obstacle')
        self.assertAlmostEqual(seen['avoid_tracked']['certainty_threshold'], 0.7)  # Fig. 51


class BadRules(unittest.TestCase):
    def refused(self, doc, *words):
        with self.assertRaises(rules.RuleError) as e:
            rules.parse(doc, 'bad.yaml')
        for w in ('bad.yaml',) + words:
            self.assertIn(w, str(e.exception))

    def test_refusals_name_the_rule_and_field(self):
        ok = {'name': 'r', 'if': {}, 'add': [{'id': 'a', 'schema': 'move_ahead'}]}
        rules.parse({'rules': [ok]})
        self.refused({'rules': []}, 'rules', 'non-empty')
        self.refused({'rules': [ok], 'extra': 1}, 'extra', 'unknown key')
        self.refused({'terrain_kinds': {'tile': 'corridor'}, 'rules': [ok]}, 'terrain_kinds.tile', 'corridor')
        self.refused({'rules': [dict(ok, add=[{'id': 'a', 'schema': 'fly'}])]}, "rules[0] 'r'.add[0].schema", 'fly')
        self.refused({'rules': [dict(ok, **{'if': {'colour': 'red'}})]}, "rules[0] 'r'.if.colour", 'unknown fact')
        self.refused({'rules': [dict(ok, **{'if': {'terrain_below': 3}})]}, 'terrain_below', 'numeric')
        self.refused({'rules': [dict(ok, add=[{'id': 'a', 'schema': 'move_ahead', 'params': {'gain': '$speed'}}])]},
                     'params.gain', '$speed')
        self.refused({'rules': [dict(ok, add=[{'id': 'a', 'schema': 'move_ahead', 'params': {'gain': float('nan')}}])]},
                     'params.gain', 'finite')
        self.refused({'rules': [dict(ok, add=[{'id': 'a', 'schema': 'avoid_static_obstacle', 'certainty_threshold': 1.5}])]},
                     'certainty_threshold')
        self.refused({'rules': [dict(ok, add=[{'id': 'a', 'schema': 'avoid_static_obstacle', 'perceptual_schema': 'vision'}])]},
                     'perceptual_schema', 'vision')

    def test_unreadable_file(self):
        with self.assertRaises(rules.RuleError) as e:
            rules.load('/nonexistent/rules.yaml')
        self.assertIn('/nonexistent/rules.yaml', str(e.exception))


if __name__ == '__main__':
    unittest.main()
