#!/usr/bin/env python3
"""aura_msgs: every field is documented, and every message, service and action is generated and
serializes and deserializes to the same value."""
import glob
import importlib
import io
import os
import re
import unittest

PKG = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))
FIELD = re.compile(r'^\s*([A-Za-z0-9_/\[\]]+)\s+([A-Za-z_][A-Za-z0-9_]*)\s*(=.*)?$')


def definitions():
    for kind in ('msg', 'srv', 'action'):
        for path in sorted(glob.glob(os.path.join(PKG, kind, '*.' + kind))):
            yield kind, path


class MessagesTest(unittest.TestCase):
    def test_every_field_has_a_comment(self):
        undocumented = []
        for _, path in definitions():
            with open(path) as f:
                for n, line in enumerate(f, 1):
                    body = line.split('#', 1)[0].rstrip()
                    if not body.strip() or body.strip() == '---':
                        continue
                    m = FIELD.match(body)
                    self.assertTrue(m, '%s:%d: not a field: %r' % (path, n, line))
                    ftype, name, const = m.groups()
                    if const:
                        continue  # constants are named for what they mean
                    if ftype in ('Header', 'std_msgs/Header'):
                        continue
                    if '#' not in line:
                        undocumented.append('%s:%d: %s' % (os.path.basename(path), n, line.strip()))
        self.assertEqual(undocumented, [], 'fields without a comment:\n' + '\n'.join(undocumented))

    def test_every_definition_is_generated_and_round_trips(self):
        msg_mod = importlib.import_module('aura_msgs.msg')
        srv_mod = importlib.import_module('aura_msgs.srv')
        count = 0
        for kind, path in definitions():
            name = os.path.splitext(os.path.basename(path))[0]
            if kind == 'msg':
                classes = [getattr(msg_mod, name)]
            elif kind == 'srv':
                classes = [getattr(srv_mod, name + 'Request'), getattr(srv_mod, name + 'Response')]
            else:
                classes = [getattr(msg_mod, name + suffix) for suffix in
                           ('Action', 'ActionGoal', 'ActionResult', 'ActionFeedback', 'Goal', 'Result', 'Feedback')]
            for cls in classes:
                value = cls()
                buf = io.BytesIO()
                value.serialize(buf)
                back = cls()
                back.deserialize(buf.getvalue())
                self.assertEqual(back, value, cls.__name__)
                count += 1
        self.assertGreaterEqual(count, 40)

    def test_constants_match_the_text(self):
        from aura_msgs.msg import DrvCommand, Panic, SchemaStatus, Landmark
        # Appendix B primitives (L4373-4482) are all there.
        for c in ('MOVE', 'DRIVE', 'STOPDRIVE', 'KILLDRIVE', 'TURN', 'STEER', 'STOPSTEER', 'KILLSTEER',
                  'STOP', 'HOME', 'SETXY', 'INITXY'):
            self.assertTrue(hasattr(DrvCommand, c), c)
        self.assertEqual({Panic.STOP, Panic.AVOID, Panic.RELEASE}, {0, 1, 2})
        self.assertEqual((Landmark.CLASS_I, Landmark.CLASS_II, Landmark.CLASS_III), (1, 2, 3))
        self.assertTrue(hasattr(SchemaStatus, 'STALLED') and hasattr(SchemaStatus, 'BLOCKED'))

    def test_populated_sonar_scan_round_trips(self):
        from aura_msgs.msg import SonarScan
        s = SonarScan()
        s.header.frame_id = 'base_link'
        s.ranges = [7.77] * 24
        s.angles = [i * 0.2618 for i in range(24)]
        s.min_range, s.max_range = 0.9 * 0.3048, 25.5 * 0.3048
        buf = io.BytesIO()
        s.serialize(buf)
        back = SonarScan()
        back.deserialize(buf.getvalue())
        self.assertEqual(len(back.ranges), 24)
        self.assertAlmostEqual(back.max_range, 7.7724, places=4)


if __name__ == '__main__':
    unittest.main()
