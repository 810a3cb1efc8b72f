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
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, '..', '..', '..'))
RUNNER = os.path.join(ROOT, 'tools', 'scenario.py')
MOAT = os.path.join(HERE, 'data', 'w_grass_moat.yaml')
YARD = os.path.join(HERE, 'data', 'w_pilot_yard.yaml')
HALL = os.path.join(HERE, 'data', 'w_blocked_hall.yaml')
SIDEWALK = os.path.join(HERE, 'data', 'w_blocked_sidewalk.yaml')
SONAR_FAULTS = os.path.join(HERE, 'data', 'w_sidewalk_sonar_faults.yaml')
LOSSY_LINK = os.path.join(HERE, 'data', 'w_sidewalk_lossy_link.yaml')
STANDING = os.path.join(HERE, 'data', 'w_hall_person_standing.yaml')
GRC = os.path.join(ROOT, 'src', 'aura_drv_sim', 'worlds', 'grc_mission.yaml')
sys.path.insert(0, os.path.join(ROOT, 'tools'))
import random_field  # noqa: E402
sys.path.insert(0, HERE)
from scenario_run import run_scenario  # noqa: E402
FIELDS = ('success', 'reason', 'sim_time_s', 'wall_time_s', 'path_length_m', 'collisions', 'min_clearance_m', 'replans',
          'legs_completed', 'final_error_m')


def schemas(decision):
    """The SI ids of a pilot decision line ('...; schemas: avoid, to_goal, path; deadline 90 s')."""
    return decision.split('; schemas: ')[-1].split(';')[0].split(', ')


def windows_hold_the_landmarks(bag, world):
    """(held, in view): over the recorded run, the frames in which an active find-landmark SI's
    landmark truly projects into the image from the true pose, and how many of those the
    Expecter's window held (every sampled point of the landmark inside the image within it)."""
    import math
    import rosbag
    tool = os.path.join(ROOT, 'devel', 'lib', 'aura_cartographer', 'aura_map_tool')
    w = json.loads(subprocess.run([tool, 'dump', world], capture_output=True, text=True, check=True).stdout)
    lms = {l['name']: l for l in w['map']['landmarks']}
    truth, frames, K, mount = {}, [], None, None
    for topic, m, _ in rosbag.Bag(bag).read_messages(topics=['/drv_sim/ground_truth', '/aura/landmarks/identified',
                                                              '/camera/camera_info', '/tf_static']):
        if topic == '/drv_sim/ground_truth':
            q = m.pose.pose.orientation
            truth[round(m.header.stamp.to_sec(), 3)] = (m.pose.pose.position.x, m.pose.pose.position.y, 2 * math.atan2(q.z, q.w))
        elif topic == '/aura/landmarks/identified':
            frames.append(m)
        elif topic == '/camera/camera_info' and K is None:
            K = (m.K[0], m.K[4], m.K[2], m.K[5], m.width, m.height)
        elif topic == '/tf_static':
            for t in m.transforms:
                if t.child_frame_id.endswith('camera_link'):
                    mount = t.transform
    if K is None or mount is None:
        raise AssertionError('no camera_info or camera mount in %s' % bag)
    fx, fy, cx, cy, width, height = K
    q = mount.rotation
    # camera_link in base_link (= base_footprint): rotation matrix of the mount, then link -> optical.
    xx, yy, zz, ww = q.x, q.y, q.z, q.w
    Rm = [[1 - 2 * (yy * yy + zz * zz), 2 * (xx * yy - zz * ww), 2 * (xx * zz + yy * ww)],
          [2 * (xx * yy + zz * ww), 1 - 2 * (xx * xx + zz * zz), 2 * (yy * zz - xx * ww)],
          [2 * (xx * zz - yy * ww), 2 * (yy * zz + xx * ww), 1 - 2 * (xx * xx + yy * yy)]]
    t_m = (mount.translation.x, mount.translation.y, mount.translation.z)

    def project(pose, p):
        x, y, yaw = pose
        c, sn = math.cos(yaw), math.sin(yaw)
        cam = (x + c * t_m[0] - sn * t_m[1], y + sn * t_m[0] + c * t_m[1], t_m[2])
        d = [p[i] - cam[i] for i in range(3)]
        d = (c * d[0] + sn * d[1], -sn * d[0] + c * d[1], d[2])  # into base_footprint
        link = [sum(Rm[r][k] * d[r] for r in range(3)) for k in range(3)]  # into camera_link
        ox, oy, oz = -link[1], -link[2], link[0]  # into the optical frame
        if oz < 0.05:
            return None
        return (fx * ox / oz + cx, fy * oy / oz + cy)

    held = in_view = 0
    for f in frames:
        pose = truth.get(round(f.header.stamp.to_sec(), 3))
        if pose is None:
            continue
        wins = dict(zip(f.searched, f.windows))
        for name in f.active:
            l = lms[name]
            if l.get('segment'):
                (ax, ay), (bx, by) = l['segment']
                pts = [(ax + (bx - ax) * i / 40.0, ay + (by - ay) * i / 40.0, 0.0) for i in range(41)]
            else:
                pts = [(l['position'][0], l['position'][1], l['height'] * i / 20.0) for i in range(21)]
            px = [q for q in (project(pose, p) for p in pts) if q and -0.5 <= q[0] <= width - 0.5 and -0.5 <= q[1] <= height - 0.5]
            if not px:
                continue
            in_view += 1
            wnd = wins.get(name)
            if wnd and all(wnd.x_offset - 1.0 <= u <= wnd.x_offset + wnd.width + 1.0 and
                           wnd.y_offset - 1.0 <= v <= wnd.y_offset + wnd.height + 1.0 for u, v in px):
                held += 1
    return held, in_view


def run(world, *args, env=None):
    """The runner on `world`. Missions here test the pilot and the reactive layer: they run on the
    true pose (--localization ground_truth) unless they say otherwise."""
    if '--localization' not in args:
        args = ('--localization', 'ground_truth') + tuple(args)
    return run_scenario(world, args, env=env, timeout=1800)


class RunnerInput(unittest.TestCase):
    """What the runner refuses before it starts anything: a clear line, no traceback, no result."""

    def refused(self, *args):
        out = tempfile.mkdtemp(prefix='aura_scenario_')
        p = subprocess.run(['/usr/bin/python3', RUNNER] + list(args) + ['--out', out, '--quiet'],
                           capture_output=True, text=True, timeout=120)
        self.assertNotEqual(p.returncode, 0)
        self.assertNotIn('Traceback', p.stderr)
        self.assertFalse(os.path.exists(os.path.join(out, 'result.json')))
        return p.stderr

    def test_a_sensor_fault_on_a_sensor_the_robot_lacks_is_refused(self):
        with open(SONAR_FAULTS) as f:
            text = f.read().replace('map: sidewalk_lawn.yaml', 'map: ' + os.path.join(HERE, 'data', 'sidewalk_lawn.yaml'))
        bad = os.path.join(tempfile.mkdtemp(prefix='aura_scenario_'), 'w.yaml')
        with open(bad, 'w') as f:
            f.write(text.replace('{sonar: 6, fault: max}', '{sonar: 30, fault: max}'))
        err = self.refused(bad, '--localization', 'ground_truth')
        self.assertIn('sensor_faults[1]: sonar 30: the robot has sonars 0 to 23', err)

    def test_a_map_file_is_not_a_world(self):
        err = self.refused(os.path.join(ROOT, 'maps', 'umass_grc_outdoor.yaml'))
        self.assertIn('umass_grc_outdoor.yaml is a map file, not a world file', err)

    def test_a_goal_or_a_time_that_is_not_a_number(self):
        self.assertIn("--goal: must be a finite number, not 'nan'", self.refused(MOAT, '--goal', 'nan', 'nan'))
        self.assertIn("--goal: must be a number, not 'x'", self.refused(MOAT, '--goal', 'x', '1'))
        self.assertIn("--timeout: must be a finite number, not 'inf'", self.refused(MOAT, '--timeout', 'inf'))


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

    def test_by_default_nothing_listens_beyond_loopback(self):
        # ROS 1 has no authentication: with neither ROS_IP nor ROS_HOSTNAME set, the master,
        # rosout and every node listen on loopback alone (the sockets of the run's processes,
        # from /proc, at the mission's end: 30 s into the lawn crossing, every node is up).
        env = {k: v for k, v in os.environ.items() if k not in ('ROS_IP', 'ROS_HOSTNAME')}
        rc, r, out = run(MOAT, '--timeout', '30', env=env)
        self.assertIn('timeout', r['reason'])
        listening = r['listening']
        commands = {s['command'] for s in listening}
        for node in ('rosmaster', 'drv_sim', 'vehicle_interface', 'cartographer', 'navigator', 'mission_planner',
                     'motor_schema_manager', 'pilot', 'sonar_processor', 'panic_monitor'):
            self.assertTrue(any(node in c for c in commands), '%s listens on nothing? %s' % (node, sorted(commands)))
        exposed = [s for s in listening if not (s['address'].startswith('127.') or s['address'] == '::1')]
        self.assertEqual(exposed, [], 'listening beyond loopback (%s)' % out)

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
        self.assertTrue(any('path' in schemas(d) for d in legs), 'a stay-on-path leg on the concrete way')
        self.assertTrue(all('avoid' in schemas(d) for d in legs), 'avoid-static-obstacle on every leg')
        # The cone traps the fields: the pilot either detours locally or fails the leg upward.
        self.assertTrue(r['local_reorientations'] + r['replans'] >= 1, 'nothing noticed the trap')
        self.assertEqual(len(r['leg_failures']), r['replans'], 'every failed leg was replanned')


    def test_a_blocked_sidewalk_is_bypassed_by_yielding(self):
        rc, r, out = run(SIDEWALK, '--timeout', '1500')
        self.assertEqual(rc, 0, '%s; see %s' % (r['reason'], out))
        self.assertEqual(r['collisions'], 0)
        self.assertEqual(r['replans'], 0, 'the sidewalk yields: no new route')
        self.assertLess(r['final_error_m'], 0.5, out)
        with open(os.path.join(out, 'ros.log')) as f:
            log = f.read()
        self.assertIn("'path' yields: the path is blocked", log, 'stay-on-path yielded (Fig. 49)')
        with open(os.path.join(out, 'decisions.txt')) as f:
            legs = [d for d in f.read().splitlines() if '; rules: ' in d]
        self.assertTrue(legs and 'sidewalk' in legs[0] and 'path' in schemas(legs[0]), legs[:1])

    def test_a_blocked_hall_is_replanned_through_the_other_hall(self):
        rc, r, out = run(HALL, '--timeout', '2500')
        self.assertEqual(rc, 0, '%s; see %s' % (r['reason'], out))
        self.assertEqual(r['collisions'], 0)
        self.assertGreaterEqual(r['replans'], 1, 'the hall does not yield: a new route')
        self.assertTrue(any('blocked' in f for f in r['leg_failures']), r['leg_failures'])
        self.assertLess(r['final_error_m'], 0.5)
        # Round the offices by the north hall: at least the long way (~120 ft) was driven.
        self.assertGreater(r['path_length_m'], 30.0)

    def test_the_grc_demo_mission(self):
        # The demo as it runs: the robot localizes itself (--localization aura, the demo's default)
        # from its camera, encoders and map along the GRC sidewalk.
        bag = os.path.join(tempfile.mkdtemp(prefix='aura_grc_'), 'run.bag')
        rc, r, out = run(GRC, '--impassable', 'grass', '--timeout', '4000', '--record', bag, '--localization', 'aura')
        self.assertEqual(rc, 0, '%s; see %s' % (r['reason'], out))
        self.assertEqual(r['collisions'], 0)
        self.assertLess(r['final_error_m'], 0.5)
        self.assertGreater(r['min_clearance_m'], 0.0)
        self.assertEqual(r['localization'], 'aura')
        self.assertGreater(r['landmark_fixes'], 500)
        self.assertLessEqual(r['localization_error_m']['p95'], 0.5, out)
        self.assertLessEqual(r['heading_error_deg']['p95'], 2.0, out)
        self.assertGreaterEqual(r['sum_containment'], 0.95, out)
        # The bag holds the chain from the schemas' vector to the DRV's setpoint.
        import rosbag
        with rosbag.Bag(bag) as b:
            counts = {t: b.get_message_count(t) for t in ('/motor_command', '/drv/cmd', '/drv/encoders', '/aura/sum')}
        self.assertTrue(all(n > 100 for n in counts.values()), counts)
        # The Expecter's windows held the true landmark in the frames where it was in view.
        held, in_view = windows_hold_the_landmarks(bag, GRC)
        self.assertGreater(in_view, 1000, 'landmarks were in view (%d frames x SIs)' % in_view)
        self.assertGreaterEqual(held, 0.95 * in_view, 'the window held the landmark in %d of %d' % (held, in_view))
        with open(os.path.join(out, 'decisions.txt')) as f:
            legs = [d for d in f.read().splitlines() if '; rules: ' in d]
        self.assertTrue(all('avoid_moving' in schemas(d) for d in legs), 'avoid-moving-obstacle on every outdoor leg (Fig. 51)')

    # Every AuRA node on the sidewalk mission, killed in turn (SIGKILL, as a crash): the
    # vehicle interface, the schema manager, the sonar processor, the panic monitor, the pilot,
    # the navigator, the mission planner (the runner's action goal must survive it) and the
    # cartographer. The runner holds the simulation until roslaunch has each back.
    KILLS = ('vehicle_interface@25', 'motor_schema_manager@50', 'sonar_processor@75', 'panic_monitor@100',
             'pilot@125', 'navigator@150', 'mission_planner@175', 'cartographer@200')

    def killed(self, kills):
        args = ['--timeout', '1500']
        for k in kills:
            args += ['--kill', k] if not k.startswith('pilot@') else ['--kill-pilot-at', k.split('@')[1]]
        rc, r, out = run(SIDEWALK, *args)
        done = r.get('kills', [])
        self.assertEqual([k['node'].lstrip('/') + '@%g' % k['at_s'] for k in done], list(kills), out)
        for k in done:
            self.assertNotIn('not_back', k, '%s did not come back: %s (%s)' % (k['node'], k.get('not_back'), out))
            self.assertNotEqual(k['pid_before'], k['pid_after'])
            self.assertTrue(k['at_rest'], 'the system was not at rest when %s was killed (%s)' % (k['node'], out))
        self.assertEqual(r['collisions'], 0, out)
        self.assertEqual(rc, 0, '%s (%s)' % (r['reason'], out))
        self.assertLess(r['final_error_m'], 0.5)
        return r, out

    def test_a_failing_sonar_ring_is_ridden_out(self):
        # The front transducer stuck at 0.9 ft from 20 s, the 90 degree one never hearing an
        # echo, bank 2 dead from 120 s: every consumer of the ring finds the stuck one once the
        # robot has turned under it and takes its readings for no echo (else the panic stop
        # holds the robot for good), and the crate is passed with what is left of the ring.
        rc, r, out = run(SONAR_FAULTS, '--timeout', '1500', '--localization', 'ground_truth')
        self.assertEqual(rc, 0, '%s (%s)' % (r['reason'], out))
        self.assertEqual(r['collisions'], 0, out)
        self.assertLess(r['final_error_m'], 0.5)
        with open(os.path.join(out, 'ros.log')) as f:
            stuck = [line for line in f if 'a stuck transducer' in line]
        for node in ('panic_monitor', 'motor_schema_manager', 'sonar_processor', 'cartographer'):
            found = [line for line in stuck if node + ':' in line]
            self.assertEqual(len(found), 1, '%s: %s (%s)' % (node, found, out))
            self.assertIn('sonar 0 reads 0.274 m', found[0])
            self.assertGreater(float(found[0].split(', ')[1].split(']')[0]), 20.0, 'not before the fault')

    def test_a_lossy_command_link_is_ridden_out(self):
        # From 10 s the host's setpoints reach the drive half a second late, a fifth of them not
        # at all: the drive's watchdog stops it at every gap longer than its timeout, and the
        # mission still passes the crate and arrives, nothing touched.
        rc, r, out = run(LOSSY_LINK, '--timeout', '1500', '--localization', 'ground_truth')
        self.assertEqual(rc, 0, '%s (%s)' % (r['reason'], out))
        self.assertEqual(r['collisions'], 0, out)
        self.assertLess(r['final_error_m'], 0.5)
        with open(os.path.join(out, 'ros.log')) as f:
            log = f.read()
        self.assertIn('from t=10.00 s the command link loses 20% of the setpoints and delivers the rest 0.50 s late', log)
        lost = [line.split('has lost ')[1].split(' setpoints')[0].split(' of ') for line in log.splitlines()
                if 'the command link has lost' in line]
        self.assertTrue(lost, out)
        n, of = (int(x) for x in lost[-1])
        self.assertGreater(of, 1000, out)
        self.assertAlmostEqual(n / of, 0.2, delta=0.03, msg=out)
        self.assertIn('the drive stops until setpoints come again', log, 'the watchdog took the gaps (%s)' % out)

    def test_someone_standing_in_the_only_way_is_waited_for(self):
        # The hall to room 205 is the only way, and a person stands in it until 240 s: the hall's
        # stay-on-path does not yield, the leg is blocked, no other way leads to the goal; the
        # way is tried again and its leg waits on the blockage (L3615) until the person has gone.
        rc, r, out = run(STANDING, '--timeout', '1500', '--localization', 'ground_truth')
        self.assertEqual(rc, 0, '%s (%s)' % (r['reason'], out))
        self.assertEqual(r['collisions'], 0, out)
        self.assertLess(r['final_error_m'], 0.5)
        self.assertGreater(r['sim_time_s'], 240.0, 'not before the person left (%s)' % out)
        with open(os.path.join(out, 'decisions.txt')) as f:
            decisions = f.read()
        self.assertIn('blocked on the only way to the goal', decisions, out)
        with open(os.path.join(out, 'ros.log')) as f:
            self.assertIn('closes every way to the goal', f.read(), out)

    def test_every_node_killed_mid_mission_comes_back_and_the_run_repeats(self):
        r1, out1 = self.killed(self.KILLS)
        self.assertEqual(r1.get('pilot_killed_at_s'), 125.0)
        # The kills come at instants of simulated time, once the system is at rest, and the
        # simulation waits for each node to be back; a respawned node takes up what it held
        # (the schema manager the pilot's latched command, the navigator its kept route, the
        # mission planner its goal and the navigator's route) and waits for nothing stamped
        # before it came back: the crashes cost the same in every run.
        r2, out2 = self.killed(self.KILLS)
        for k in ('success', 'sim_time_s', 'path_length_m', 'fingerprint'):
            self.assertEqual(r1[k], r2[k], '%s: %s then %s (see %s, %s)' % (k, r1[k], r2[k], out1, out2))

    def repeats_under_load(self, world, *args):
        rc1, r1, out1 = run(world, '--timeout', '1500', *args)
        hogs = [subprocess.Popen(['/usr/bin/python3', '-c', 'while True: pass']) for _ in range(2)]
        try:
            rc2, r2, out2 = run(world, '--timeout', '1500', *args)
        finally:
            for h in hogs:
                h.kill()
                h.wait()
        self.assertTrue(r1['success'], r1['reason'])
        self.assertIn('fingerprint', r1)
        self.assertGreaterEqual(r1['local_reorientations'], 1, 'the run was to exercise a local path reorientation (%s)' % out1)
        for k in ('success', 'sim_time_s', 'path_length_m', 'replans', 'local_reorientations', 'final_error_m', 'fingerprint'):
            self.assertEqual(r1[k], r2[k], '%s: %s quiet, %s under load (see %s, %s)' % (k, r1[k], r2[k], out1, out2))
        return r1

    def test_a_mission_repeats_exactly_under_load(self):
        # Lockstep end to end (the pilot, STM, the sonar processor and the panic monitor are
        # lockstep clients; the runner starts the mission at t = 0): the blocked sidewalk (a
        # yield, a local path reorientation) twice, the second time with both cores kept busy by
        # other processes: the same true pose, to the nanometre, at the same simulated instant.
        self.repeats_under_load(SIDEWALK)

    def test_a_mission_with_a_panic_and_a_replan_repeats_exactly_under_load(self):
        # Random field 2 (seed 2) the same way: a panic-stop and its release (the vehicle
        # interface acknowledges each panic before the panic monitor lets the simulation on), a
        # local path reorientation and a replan (the new leg's STARTED acknowledged by STM, which
        # re-anchors its grid between two scans).
        world, _ = random_field.write(2, tempfile.mkdtemp(prefix='aura_repeat_'))
        r = self.repeats_under_load(world, '--seed', '2')
        self.assertGreaterEqual(r['replans'], 1, 'the run was to exercise a replan')

    def test_seeded_random_fields_are_crossed_without_contact(self):
        # A field of 8 random unmodeled obstacles on a walled lot, seeded (tools/random_field.py):
        # zero contact in every run and at most one failure in eight. The 20-seed sweep and its
        # success rate are bench/random_fields.py's; one mission at a time.
        d = tempfile.mkdtemp(prefix='aura_fields_')
        seeds = list(range(1, 9))

        def one(seed):
            world, _ = random_field.write(seed, d)
            return (seed,) + run(world, '--timeout', '1500', '--seed', str(seed))
        runs = [one(seed) for seed in seeds]
        touched = [(seed, r['reason'], out) for seed, rc, r, out in runs if r['collisions'] != 0]
        failed = [(seed, r['reason'], out) for seed, rc, r, out in runs if rc != 0 or not r['success']]
        self.assertEqual(touched, [], 'contact in these runs')
        self.assertLessEqual(len(failed), 1, 'more than one failure in eight: %s' % failed)
        for seed, rc, r, out in runs:
            if r['success']:
                self.assertLess(r['final_error_m'], 0.5, 'seed %d; see %s' % (seed, out))

if __name__ == '__main__':
    unittest.main()
