#!/usr/bin/env python3
"""A seeded, lockstepped mission gives the same run, to the last bit, whatever the machine's load.

Runs determinism.launch (drv_sim, vehicle interface and a waypoint-following motor source, all
lockstepped, in the `harv` namespace) on a private ROS master three times: seed 7, seed 7 again
with both cores kept busy by other processes, and seed 8. drv_sim logs every true pose, encoder
pose, sonar reading and camera frame (a hash of its bytes); the two seed-7 logs must be identical
and the seed-8 one must differ.
"""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
LAUNCH = os.path.join(HERE, 'determinism.launch')


def run_mission(seed, port, load=False):
    fd, log = tempfile.mkstemp(prefix='aura_determinism_%d_' % seed, suffix='.csv')
    os.close(fd)
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port)
    env['PATH'] = '/usr/bin:' + env.get('PATH', '')
    hogs = []
    if load:
        hogs = [subprocess.Popen([sys.executable, '-c', 'while True: pass']) for _ in range(2)]
    try:
        p = subprocess.run(['roslaunch', '-p', str(port), '--screen', LAUNCH,
                            'seed:=%d' % seed, 'log:=' + log],
                           env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
    finally:
        for h in hogs:
            h.kill()
            h.wait()
    with open(log) as f:
        lines = [l for l in f if not l.startswith('#')]
    os.unlink(log)
    return p.returncode, p.stdout.decode(errors='replace'), lines


def summary(lines):
    poses = [l.split(',') for l in lines if l.startswith('pose,')]
    sonar = [l for l in lines if l.startswith('sonar,')]
    path = 0.0
    for a, b in zip(poses, poses[1:]):
        path += ((float(b[2]) - float(a[2])) ** 2 + (float(b[3]) - float(a[3])) ** 2) ** 0.5
    return poses, sonar, path


class DeterminismTest(unittest.TestCase):
    def test_seeded_mission_repeats_exactly(self):
        rc1, out1, a = run_mission(7, 11611)
        self.assertEqual(rc1, 0, out1[-3000:])
        rc2, out2, b = run_mission(7, 11612, load=True)
        self.assertEqual(rc2, 0, out2[-3000:])
        rc3, out3, c = run_mission(8, 11613)
        self.assertEqual(rc3, 0, out3[-3000:])

        poses, sonar, path = summary(a)
        self.assertGreater(len(poses), 2900, 'a pose every 20 ms for 60 s')
        self.assertGreater(len(sonar), 24 * 400, 'the ring fired all along')
        self.assertGreater(path, 15.0, 'the robot really drove the waypoints (%.1f m)' % path)
        self.assertNotIn('going on without them', out1 + out2, 'no lockstep consumer timed out')
        frames = [l for l in a if l.startswith('frame,')]
        self.assertGreaterEqual(len(frames), 119, 'a camera frame every 0.5 s for 60 s (%d)' % len(frames))
        self.assertEqual(len({l.split(',')[3] for l in frames}), len(frames), 'the robot moved: every frame differs')

        self.assertEqual(len(a), len(b))
        first = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), None)
        self.assertIsNone(first, 'runs diverge at line %s: %r vs %r' % (
            first, a[first] if first is not None else '', b[first] if first is not None else ''))
        self.assertNotEqual(a, c, 'another seed gives another run (odometry error and sonar noise)')


if __name__ == '__main__':
    import rosunit
    rosunit.unitrun('aura_drv_sim', 'determinism', DeterminismTest)
