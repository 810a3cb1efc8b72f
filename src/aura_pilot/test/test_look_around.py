#!/usr/bin/env python3
"""Looking for landmarks when lost: the robot turns on the spot a step at a time, starts the leg
afresh when found, and gives up after its full turns instead of turning for ever where no
landmark is in sight; going on blind it does not stop to look again until it has been found."""
import math
import unittest

from aura_pilot.look_around import LookAround

STEP = math.radians(30.0)


class LookAroundTest(unittest.TestCase):
    def run_for(self, la, t0, t1, lost, dt=0.1):
        """The answers of update() every dt from t0 to t1 (s), the steps' headings apart."""
        out, headings = [], []
        for i in range(int(round((t1 - t0) / dt))):
            what, h = la.update(t0 + i * dt, lost, 1.0)
            out.append(what)
            if h is not None:
                headings.append(h)
        return out, headings

    def test_nothing_happens_while_not_lost(self):
        la = LookAround(STEP, 4.0, 1.0)
        out, _ = self.run_for(la, 0.0, 10.0, lost=False)
        self.assertEqual(set(out), {LookAround.NOTHING})

    def test_a_full_turn_in_steps_then_gives_up_and_goes_on_blind(self):
        la = LookAround(STEP, 4.0, 1.0)
        out, headings = self.run_for(la, 0.0, 60.0, lost=True)
        self.assertEqual(len(headings), 12)  # 360 / 30
        for k, h in enumerate(headings, 1):
            self.assertAlmostEqual(h, 1.0 + k * STEP)
        self.assertEqual(out.count(LookAround.GIVE_UP), 1)
        self.assertAlmostEqual(out.index(LookAround.GIVE_UP) * 0.1, 48.0, places=6)  # 12 steps of 4 s
        # Still lost, it never stops to look again.
        self.assertEqual(set(out[out.index(LookAround.GIVE_UP) + 1:]), {LookAround.NOTHING})
        more, headings = self.run_for(la, 60.0, 600.0, lost=True)
        self.assertEqual(set(more), {LookAround.NOTHING})
        self.assertEqual(headings, [])

    def test_found_while_looking_starts_the_leg_afresh(self):
        la = LookAround(STEP, 4.0, 1.0)
        self.run_for(la, 0.0, 10.0, lost=True)
        self.assertEqual(la.update(10.0, False, 1.0), (LookAround.FOUND, None))
        self.assertIsNone(la.since())
        self.assertEqual(la.update(10.1, False, 1.0), (LookAround.NOTHING, None))

    def test_found_again_after_giving_up_and_lost_again_looks_again(self):
        la = LookAround(STEP, 4.0, 1.0)
        self.run_for(la, 0.0, 60.0, lost=True)
        self.assertEqual(la.update(60.0, False, 1.0), (LookAround.SEEING, None))
        what, h = la.update(70.0, True, 2.0)
        self.assertEqual(what, LookAround.TURN)
        self.assertAlmostEqual(h, 2.0 + STEP)
        self.assertEqual(la.since(), 70.0)

    def test_two_turns_and_none(self):
        _, headings = self.run_for(LookAround(STEP, 4.0, 2.0), 0.0, 200.0, lost=True)
        self.assertEqual(len(headings), 24)
        out, headings = self.run_for(LookAround(STEP, 4.0, 0.0), 0.0, 10.0, lost=True)
        self.assertEqual(headings, [])
        self.assertEqual(out[0], LookAround.GIVE_UP)

    def test_bad_parameters_are_refused(self):
        for args in ((0.0, 4.0, 1.0), (STEP, 0.0, 1.0), (STEP, 4.0, -1.0), (float('nan'), 4.0, 1.0)):
            with self.assertRaises(ValueError):
                LookAround(*args)


if __name__ == '__main__':
    unittest.main()
