"""Lockstep for scripts and test checkers: simulated time advances only as far as they allow.

A node that acts on simulated time from a script (a rostest checker, a mission script) joins
drv_sim's lockstep by publishing holds on `drv_sim/lockstep_hold`: a std_msgs/Header whose
frame_id names the client and whose stamp is the simulated time up to which drv_sim may run
without it. `sleep(d)` allows `d` seconds more and waits for them, so whatever the script does
between two sleeps happens at the same simulated instant however slow the machine; `released()`
lets the simulation run free while the script blocks on something that needs time to pass (a
service call that waits for a motion to end). The hold in force goes out again every half second
of wall time: drv_sim gives up on a client that has said nothing for its lockstep_timeout, and a
script may hold the simulation longer than that on purpose (while a node it killed comes back).
"""
import contextlib
import math
import threading
import time

import rosgraph
import rospy
from std_msgs.msg import Header

# Far enough in the future to mean "never hold me" (rospy.Time takes 32-bit seconds).
FOREVER = rospy.Time(2 ** 31)


class LockstepClient:
    def __init__(self, name=None, topic='drv_sim/lockstep_hold', connect_timeout=30.0):
        self.name = name or rospy.get_name()
        self.pub = rospy.Publisher(topic, Header, queue_size=100, tcp_nodelay=True)
        # Holds published before drv_sim has connected would be lost: wait for it (wall time).
        end = time.monotonic() + connect_timeout
        while self.pub.get_num_connections() == 0:
            if time.monotonic() > end or rospy.is_shutdown():
                raise RuntimeError('lockstep: nobody subscribes to %s (is drv_sim running with lockstep?)'
                                   % self.pub.resolved_name)
            time.sleep(0.01)
        self._lock = threading.Lock()
        self._until = None
        self._waiting = None
        rospy.Subscriber('drv_sim/lockstep_waiting', Header, self._on_waiting, tcp_nodelay=True)
        self.hold(rospy.Time.now())
        threading.Thread(target=self._repeat, daemon=True).start()

    def hold(self, until):
        """Let simulated time run up to `until` (rospy.Time) and no further, until told otherwise."""
        with self._lock:  # a repeat never goes out after, and undoes, a newer hold
            self._until = until
            self.pub.publish(Header(stamp=until, frame_id=self.name))

    def _repeat(self):
        while not rospy.is_shutdown():
            time.sleep(0.5)
            with self._lock:
                try:
                    self.pub.publish(Header(stamp=self._until, frame_id=self.name))
                except rospy.ROSException:  # the node is shutting down: its topics are closed
                    return

    def _on_waiting(self, h):
        self._waiting = h

    def at_rest(self, timeout=10.0):
        """Wait (wall time, up to `timeout`) until drv_sim says every consumer has answered for
        the instant it stands at and this client's hold alone keeps it there: nothing of that
        instant is still on its way. True when it did."""
        end = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < end:
            w = self._waiting
            if w is not None and w.stamp == rospy.Time.now() and w.frame_id.split() == [self.name]:
                return True
            time.sleep(0.001)
        return False

    def sleep(self, seconds):
        """Allow `seconds` of simulated time and wait for them to pass."""
        until = rospy.Time.now() + rospy.Duration(seconds)
        self.hold(until)
        # Wait for `until` itself, not for a duration: rospy.sleep(d) re-reads the clock and
        # waits for that + d, so a /clock arriving between the two reads made it wait past the
        # hold, for a time the simulator would never reach (a 5 s lockstep timeout each time).
        # With 1 us of slack: the simulator's clock is a sum of 2 ms steps that drifts below
        # round instants (521.279999999 for 521.28); it stops at the last step the hold allows,
        # and a wait for the round instant itself never ended (the 5 s lockstep timeouts seen at
        # the same simulated times, 521, 563, 605 s, run after run).
        cond = rospy.rostime.get_rostime_cond()
        until_ = until - rospy.Duration(0, 1000)
        while not rospy.is_shutdown() and rospy.Time.now() < until_:
            with cond:
                cond.wait(0.1)

    @contextlib.contextmanager
    def released(self):
        """Run free inside the block (the script waits on something that needs time to pass)."""
        self.hold(FOREVER)
        try:
            yield
        finally:
            self.hold(rospy.Time.now())

    def leave(self):
        self.hold(FOREVER)


class HoldWatch:
    """The lockstep's holds as they are heard, while it is open: who sends them (each node's
    caller id) and when (wall time). A C++ client repeats its hold from its callback queue, after
    whatever input had been queued before; so once every client has repeated it twice since an
    instant the simulation stands at, each has taken in what had been sent to it by then (a
    client that holds a little ahead of its last input may still have had one to take in when
    the simulation came to rest)."""

    def __init__(self, topic='drv_sim/lockstep_hold'):
        self._topic = rospy.resolve_name(topic)
        self._lock = threading.Lock()
        self._heard = {}  # caller id -> wall instants of its latest holds
        self.sub = rospy.Subscriber(topic, Header, self._on_hold, queue_size=1000, tcp_nodelay=True)

    def _on_hold(self, h):
        now = time.monotonic()
        with self._lock:
            self._heard.setdefault(h._connection_header['callerid'], []).append(now)
            del self._heard[h._connection_header['callerid']][:-4]

    def clients(self):
        """The nodes that publish holds, by the master, this one left out."""
        pubs, _, _ = rosgraph.Master(rospy.get_name()).getSystemState()
        return sorted(n for t, ns in pubs if t == self._topic for n in ns if n != rospy.get_name())

    def heard_since(self, node, since):
        """How many holds `node` has sent since the monotonic instant `since`."""
        with self._lock:
            return sum(1 for t in self._heard.get(node, []) if t > since)

    def settled(self, clients, repeats=2, timeout=10.0):
        """Wait (wall time, up to `timeout`) until each of `clients` has repeated its hold
        `repeats` times since this call. Those that did not, by name (empty when all did)."""
        since = time.monotonic()
        end = since + timeout
        while not rospy.is_shutdown():
            late = [n for n in clients if self.heard_since(n, since) < repeats]
            if not late or time.monotonic() > end:
                return late
            time.sleep(0.005)
        return clients

    def close(self):
        self.sub.unregister()


class AckedPublisher:
    """A publisher whose messages are acknowledged on `ack_topic` (std_msgs/Header: the message's
    seq and stamp, frame_id its sender), as the motor schema manager acknowledges
    aura/schema_command. `publish(msg)` stamps the message with the current (simulated) time
    unless it has a stamp, publishes it and waits (wall time) for its acknowledgement. A lockstep
    client that publishes this way between two sleeps holds the simulation at the message's stamp
    until the receiver has it, so it takes effect at the same simulated instant in every run."""

    def __init__(self, topic, msg_class, ack_topic, latch=False, queue_size=10):
        import threading
        self._cond = threading.Condition()
        self._acks = []
        self.pub = rospy.Publisher(topic, msg_class, queue_size=queue_size, latch=latch, tcp_nodelay=True)
        self.sub = rospy.Subscriber(ack_topic, Header, self._on_ack, queue_size=100, tcp_nodelay=True)
        self.name = rospy.get_name()

    def _on_ack(self, h):
        if h.frame_id != self.name:
            return
        with self._cond:
            self._acks.append((h.seq, h.stamp))
            del self._acks[:-100]
            self._cond.notify_all()

    def _connected(self):
        """The nodes that acknowledge (publishers of the ack topic we are connected to) all
        subscribe to the topic through a connection of ours."""
        try:
            ackers = {c.callerid_pub for c in list(self.sub.impl.connections)}
            readers = {c.endpoint_id for c in list(self.pub.impl.connections)}
        except AttributeError:  # another rospy: by the counts only
            return self.pub.get_num_connections() > 0 and self.sub.get_num_connections() > 0
        return bool(ackers) and ackers <= readers

    def get_num_connections(self):
        return self.pub.get_num_connections()

    def publish(self, msg, timeout=5.0):
        """Publish and wait up to `timeout` wall seconds for the acknowledgement; True if it came."""
        if msg.header.stamp.is_zero():
            msg.header.stamp = rospy.Time.now()
        # Both ends connected first: a message sent before would be acknowledged to nobody, or
        # not reach the node that acknowledges (other nodes may subscribe to the topic too).
        end = time.monotonic() + timeout
        while not self._connected() and not rospy.is_shutdown():
            if time.monotonic() > end:
                break
            time.sleep(0.005)
        with self._cond:
            self.pub.publish(msg)  # rospy fills in msg.header.seq
            key = (msg.header.seq, msg.header.stamp)
            end = max(end, time.monotonic() + 1.0)
            while key not in self._acks and not rospy.is_shutdown():
                left = end - time.monotonic()
                if left <= 0:
                    rospy.logwarn('%s: no acknowledgement on %s of the message %d on %s after %.1f s', self.name,
                                  self.sub.resolved_name, msg.header.seq, self.pub.resolved_name, timeout)
                    return False
                self._cond.wait(min(left, 0.1))
        return True


def wait_for_tick(stamps, period=0.02, what='the samples', timeout=10.0):
    """Wait (wall time; simulated time is held) until each of `stamps` (functions returning the
    stamp, in seconds, of the last message of a stream) has reached the last tick of `period`
    at or before now. Raises AssertionError naming `what` when they stop coming."""
    tick = math.floor(rospy.get_time() / period + 1e-6) * period - 1e-6
    end = time.monotonic() + timeout
    while any(s() < tick for s in stamps):
        if time.monotonic() > end:
            raise AssertionError('%s stopped coming' % what)
        time.sleep(0.0005)

