"""Faults injected into a running system: a node killed as a crash kills it (SIGKILL: no
shutdown, no unregistering), at an instant of simulated time the caller holds, and waited for
until roslaunch has it back, so that the run goes on from the same state in every run.

A node is back when a new process answers at its name, has registered every topic the old one
had, and is connected on each of them to the nodes at the other end. The caller (a lockstep
client) holds the simulation meanwhile: the node's absence lasts no simulated time, however long
the restart takes on the wall clock, and what it misses is what a crash costs, not what the
machine's load decides.
"""
import os
import signal
import time
from xmlrpc.client import ServerProxy


def parse_kill(text):
    """'NODE@S' -> ('/NODE', S)."""
    node, sep, at = text.rpartition('@')
    if not sep or not node:
        raise ValueError("'%s' is not NODE@SECONDS (e.g. vehicle_interface@120)" % text)
    s = float(at)
    if not (s >= 0 and s < float('inf')):
        raise ValueError("'%s': the instant must be a finite number of seconds >= 0" % text)
    return ('/' + node.lstrip('/'), s)


def _proxy(master, name):
    try:
        return ServerProxy(master.lookupNode(name))
    except Exception:  # not registered (yet), or the master is gone
        return None


def pid_of(master, name):
    p = _proxy(master, name)
    if p is None:
        return None
    try:
        code, _, pid = p.getPid(master.caller_id)
        return pid if code == 1 else None
    except (OSError, Exception):  # the old process's URI: nobody answers there any more
        return None


def topics_of(master, name):
    """(published, subscribed) topic names of a node, from the master."""
    pubs, subs, _ = master.getSystemState()
    return ({t for t, ns in pubs if name in ns}, {t for t, ns in subs if name in ns})


def _missing(master, name, pubs, subs):
    """What still keeps the node from being back: topics not registered or not connected."""
    now_pubs, now_subs = topics_of(master, name)
    missing = sorted((pubs - now_pubs) | (subs - now_subs))
    if missing:
        return 'not registered: ' + ', '.join(missing)
    all_pubs, all_subs, _ = master.getSystemState()
    others_pub = {t: set(ns) - {name} for t, ns in all_pubs}
    others_sub = {t: set(ns) - {name} for t, ns in all_subs}
    p = _proxy(master, name)
    if p is None:
        return 'not answering'
    try:
        code, _, bus = p.getBusInfo(master.caller_id)
    except Exception:
        return 'not answering'
    inbound = {c[4] for c in bus if len(c) > 4 and c[2] in ('i', 'in')}
    outbound = {c[4] for c in bus if len(c) > 4 and c[2] in ('o', 'out')}
    unconnected = sorted(t for t in subs if others_pub.get(t) and t not in inbound)
    unconnected += sorted(t for t in pubs if others_sub.get(t) and t not in outbound)
    return ('not connected: ' + ', '.join(unconnected)) if unconnected else ''


def kill_and_wait_back(master, name, timeout=60.0, rejoined=None):
    """Kill `name` with SIGKILL and wait (wall time, up to `timeout`) until it is back.
    `rejoined(since)`, for a node in the lockstep: whether it has held the lockstep since the
    monotonic instant `since`, when its new process was first seen (a node holds it only once
    its inputs are in). Returns a dict:
    node, pid_before, pid_after, back_after_wall_s, and `not_back` with the reason when it did
    not come back in time."""
    pid = pid_of(master, name)
    if pid is None:
        return {'node': name, 'not_back': 'no such node is running'}
    pubs, subs = topics_of(master, name)
    t0 = time.monotonic()
    os.kill(pid, signal.SIGKILL)
    why = 'no new process'
    new_seen = None
    while time.monotonic() - t0 < timeout:
        now = pid_of(master, name)
        if now is not None and now != pid:
            new_seen = new_seen or time.monotonic()  # after it, no hold comes from the old process
            why = _missing(master, name, pubs, subs)
            if not why and rejoined is not None and not rejoined(new_seen):
                why = 'not holding the lockstep again'
            if not why:
                return {'node': name, 'pid_before': pid, 'pid_after': now,
                        'back_after_wall_s': round(time.monotonic() - t0, 2)}
        time.sleep(0.05)
    return {'node': name, 'pid_before': pid, 'not_back': why}
