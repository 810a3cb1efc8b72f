"""Looking for landmarks when lost (L3257; digest ch3 G12), ROS-free.

"If the robot becomes sufficiently disoriented ... it can then stop and look around for familiar
and easily discernible landmark features" (L3257). The leg waits while the robot turns on the spot
in steps of `turn` radians, `step` seconds each, so that the camera sweeps the scene. The text
stops there. Where no landmark is in sight the robot would turn for ever, each turn adding
rotational error (Table 3), so after `turns` full turns the search gives up: the leg goes on by
dead reckoning, still lost, and the robot does not stop to look again until the uncertainty
manager has found it (beyond the text).

Times are seconds, headings radians; the caller turns the answers into schema instantiations.
"""
import math


class LookAround:
    # What update() asks of the caller.
    NOTHING = 'nothing'      # not lost, or lost and going on blind: the leg runs as it is
    TURN = 'turn'            # turn to `heading` (a new step of the search)
    HOLD = 'hold'            # keep turning as last asked
    FOUND = 'found'          # found during the search: the leg starts afresh
    GIVE_UP = 'give_up'      # nothing found in `turns` full turns: the leg starts afresh, blind
    SEEING = 'seeing'        # found again while going on blind

    def __init__(self, turn, step, turns):
        if not (turn > 0 and step > 0 and turns >= 0):
            raise ValueError('look-around: need a turn step > 0, a step time > 0 and turns >= 0, not %r, %r, %r'
                             % (turn, step, turns))
        self.turn, self.step, self.turns = turn, step, turns
        self.searching = None  # {'since', 'steps', 'yaw', 'next'} while looking
        self.blind = False     # lost, and a search found nothing

    def update(self, now, lost, yaw):
        """One step of the pilot's timer: `lost` as the uncertainty manager says, `yaw` the
        heading the search starts from (None: 0). Returns (what, heading or None)."""
        if self.searching is None:
            if not lost:
                if self.blind:
                    self.blind = False
                    return self.SEEING, None
                return self.NOTHING, None
            if self.blind:
                return self.NOTHING, None
            self.searching = {'since': now, 'steps': 0, 'yaw': 0.0 if yaw is None else yaw, 'next': now}
        if not lost:
            self.searching = None
            return self.FOUND, None
        s = self.searching
        if now < s['next'] - 1e-9:
            return self.HOLD, None
        if s['steps'] * self.turn >= 2.0 * math.pi * self.turns - 1e-9:
            self.searching, self.blind = None, True
            return self.GIVE_UP, None
        s['steps'] += 1
        s['next'] = now + self.step
        return self.TURN, s['yaw'] + s['steps'] * self.turn

    def since(self):
        """When the current search began (None: not searching)."""
        return None if self.searching is None else self.searching['since']
