#!/usr/bin/env python3
"""pilot: AuRA's pilot (Ch. IV §6, L2043-2063): for each leg of the navigator's route it builds
the fact base (the leg's terrain and kind of way, width, length, transition zone, first or last
leg; obstacles short-term memory holds along it), applies the rule base (config/pilot_rules.yaml,
aura_pilot.rules) and hands the resulting schema instantiations to the motor schema manager; then
it watches: goal reached (the leg is complete: the next leg, or the route is done), a hall that
reports a blockage, the robot stopped short of the goal for too long (L2043: "cessation of
motion"), or the leg's hard deadline passed (L2051: from the leg's length and the blackboard's
velocity). A failed leg is reported on aura/leg_status with the obstacles STM holds near it; the
navigator replans globally from there (local path reorientation by meadow fracturing, L2057-2063,
is not done yet).
  subscribes aura/route            aura_msgs/Route (the route-deposited flag, L1994)
             aura/schema_status    aura_msgs/SchemaStatus
             aura/stm/obstacles    aura_msgs/PerceivedObstacles (the cartographer's STM)
             aura/mission_params   aura_msgs/MissionParams (the blackboard: velocity)
  publishes  aura/schema_command   aura_msgs/SchemaCommand (the SIs of each leg)
             aura/leg_status       aura_msgs/LegStatus (STARTED, COMPLETE, FAILED: F9, F11)
             aura/pilot/decisions  std_msgs/String (every decision in words: rostopic echo it)
"""
import math
import threading

import rospy
from aura_msgs.msg import (LegStatus, MissionParams, PerceivedObstacle, PerceivedObstacles, Route, SchemaCommand,
                           SchemaInstantiation, SchemaParameter, SchemaStatus)
from std_msgs.msg import String

from aura_pilot import rules


def to_si(t, leg):
    m = SchemaInstantiation(id=t['id'], schema=t['schema'], perceptual_schema=t['perceptual_schema'],
                            certainty_threshold=t['certainty_threshold'])
    for k, v in t['params'].items():
        m.parameters.append(SchemaParameter(name=k, value=v))
    m.goal = leg.end
    m.path_start, m.path_end = leg.start, leg.end
    m.heading = math.atan2(leg.end.y - leg.start.y, leg.end.x - leg.start.x)
    return m


def near_segment(p, a, b, d):
    ax, ay, bx, by = a.x, a.y, b.x, b.y
    vx, vy = bx - ax, by - ay
    L2 = vx * vx + vy * vy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p.x - ax) * vx + (p.y - ay) * vy) / L2))
    return math.hypot(p.x - (ax + t * vx), p.y - (ay + t * vy)) <= d


class Pilot:
    def __init__(self):
        path = rospy.get_param('~rules')
        self.rules = rules.load(path)  # a bad rule base is refused whole: the node stops with the reason
        self.deadline_factor = rospy.get_param('~deadline_factor', 3.0)
        self.deadline_slack = rospy.get_param('~deadline_slack', 60.0)
        self.speed_fraction = rospy.get_param('~speed_fraction', 0.5)
        self.stop_patience = rospy.get_param('~stop_patience', 30.0)
        self.corridor = rospy.get_param('~obstacle_corridor', 1.5)
        self.velocity = 0.12192  # m/s until the blackboard says otherwise (L3589)
        self.lock = threading.Lock()
        self.route, self.leg, self.leg_start, self.deadline = None, -1, None, None
        self.stalled_since, self.obstacles, self.running_seen = None, [], False
        self.cmd_pub = rospy.Publisher('aura/schema_command', SchemaCommand, queue_size=5, latch=True)
        self.leg_pub = rospy.Publisher('aura/leg_status', LegStatus, queue_size=20)
        self.say_pub = rospy.Publisher('aura/pilot/decisions', String, queue_size=20, latch=True)
        rospy.Subscriber('aura/mission_params', MissionParams, self.on_params)
        rospy.Subscriber('aura/stm/obstacles', PerceivedObstacles, self.on_obstacles)
        rospy.Subscriber('aura/schema_status', SchemaStatus, self.on_status)
        rospy.Subscriber('aura/route', Route, self.on_route)
        rospy.Timer(rospy.Duration(0.5), self.on_timer)
        self.say('rule base %s: %d rules' % (path, len(self.rules.rules)))

    def say(self, text):
        rospy.loginfo('pilot: %s', text)
        self.say_pub.publish(String(data=text))

    def on_params(self, p):
        if p.max_velocity > 0:
            self.velocity = p.max_velocity

    def on_obstacles(self, m):
        with self.lock:
            self.obstacles = list(m.obstacles)

    def on_route(self, r):
        with self.lock:
            if self.route is not None and r.id == self.route.id:
                return
            self.route = r
            if not r.legs:
                self.leg = -1
                self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL))
                self.say('route %d withdrawn: every SI removed' % r.id)
                return
            self.say('route %d deposited: %d legs, %.1f m' % (r.id, len(r.legs), r.length))
            self.start_leg(0)

    def start_leg(self, i):
        r = self.route
        leg = r.legs[i]
        seen = [o for o in self.obstacles if near_segment(o.position, leg.start, leg.end, self.corridor + o.radius)]
        facts = self.rules.facts({'start': (leg.start.x, leg.start.y), 'end': (leg.end.x, leg.end.y), 'terrain': leg.terrain,
                                  'width': leg.width, 'length': leg.length,
                                  'crosses_transition_zone': leg.crosses_transition_zone}, i, len(r.legs), len(seen))
        sis, fired = self.rules.choose(facts)
        self.leg, self.leg_start = i, rospy.Time.now()
        budget = leg.length / max(1e-3, self.speed_fraction * self.velocity)
        self.deadline = self.leg_start + rospy.Duration(self.deadline_factor * budget + self.deadline_slack)
        self.stalled_since = None
        self.running_seen = False  # a goal-reached from the leg before may still be on its way
        self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL, instantiations=[to_si(t, leg) for t in sis]))
        self.send(LegStatus.STARTED, 'schemas: ' + ', '.join('%s (%s)' % (t['id'], t['schema']) for t in sis))
        self.say('leg %d of route %d: %s, %s, %.1f m long, %.1f m wide%s; rules: %s; schemas: %s; deadline %.0f s' % (
            i, r.id, facts['terrain'] or '?', facts['kind'], facts['leg_length'], facts['leg_width'],
            ', crosses a transition zone' if facts['crosses_transition_zone'] else '', '; '.join(fired),
            ', '.join(t['id'] for t in sis), (self.deadline - self.leg_start).to_sec()))

    def send(self, status, reason, blocking=()):
        m = LegStatus(route_id=self.route.id, leg_index=self.leg, status=status, reason=reason)
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = 'map'
        m.blocking_obstacles = list(blocking)
        self.leg_pub.publish(m)

    def fail(self, reason):
        leg = self.route.legs[self.leg]
        blocking = [o for o in self.obstacles if near_segment(o.position, leg.start, leg.end, self.corridor + o.radius)]
        self.send(LegStatus.FAILED, reason, blocking)
        self.say('leg %d failed: %s; %d obstacles from STM reported; the navigator replans' % (self.leg, reason, len(blocking)))
        self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL))
        self.leg = -1

    def on_status(self, s):
        with self.lock:
            if self.leg < 0 or self.leg_start is None or s.header.stamp <= self.leg_start:
                return
            if s.status == SchemaStatus.RUNNING:
                self.running_seen = True
            if s.status == SchemaStatus.GOAL_REACHED and (self.running_seen or (s.header.stamp - self.leg_start).to_sec() > 1.0):
                self.send(LegStatus.COMPLETE, 'goal of the leg reached')
                if self.leg + 1 < len(self.route.legs):
                    self.start_leg(self.leg + 1)
                else:
                    self.say('route %d done: the goal is reached' % self.route.id)
                    self.cmd_pub.publish(SchemaCommand(action=SchemaCommand.REPLACE_ALL))
                    self.leg = -1
            elif s.status == SchemaStatus.BLOCKED:
                self.fail('blocked: ' + s.reason)
            elif s.status == SchemaStatus.STALLED:
                if self.stalled_since is None:
                    self.stalled_since = s.header.stamp
            elif s.status == SchemaStatus.RUNNING:
                self.stalled_since = None

    def on_timer(self, _):
        with self.lock:
            if self.leg < 0:
                return
            now = rospy.Time.now()
            if self.stalled_since is not None and (now - self.stalled_since).to_sec() > self.stop_patience:
                self.fail('the robot stopped short of the goal for %.0f s (a potential-field minimum)' % self.stop_patience)
            elif self.deadline is not None and now > self.deadline:
                self.fail('the hard deadline of the leg passed (%.0f s)' % (self.deadline - self.leg_start).to_sec())


def main():
    rospy.init_node('pilot')
    try:
        Pilot()
    except rules.RuleError as e:
        rospy.logfatal('pilot: %s', e)
        raise SystemExit(1)
    rospy.spin()


if __name__ == '__main__':
    main()
