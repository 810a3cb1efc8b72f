"""What a running system exposes to the network: the TCP sockets its processes listen on, read
from /proc (Linux). ROS 1 has no authentication, so anything listening beyond
loopback can be driven by anyone who reaches the machine.

The runner starts the master and the launch; every node roslaunch starts, respawned ones
included, is a process below one of them.
"""
import os
import socket
import struct

LOOPBACK_DEFAULT = '127.0.0.1'
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
# roscpp's XML-RPC server binds every interface whatever ROS_IP says; this preloaded bind()
# keeps it on loopback while ROS_IP or ROS_HOSTNAME names loopback (aura_drv_sim/src/preload).
PRELOAD = os.path.join(ROOT, 'devel', 'lib', 'libaura_loopback.so')


def is_loopback(address):
    return address.startswith('127.') or address in ('::1', 'localhost')


def network_env(env):
    """`env` with ROS_IP set to loopback unless the user named an interface (ROS_IP or
    ROS_HOSTNAME), and then the loopback bind() preloaded: the project's default, the same as
    `./aura`'s."""
    env = dict(env)
    if not env.get('ROS_IP') and not env.get('ROS_HOSTNAME'):
        env['ROS_IP'] = LOOPBACK_DEFAULT
    named = env.get('ROS_IP') or env.get('ROS_HOSTNAME')
    if is_loopback(named) and os.path.exists(PRELOAD) and PRELOAD not in env.get('LD_PRELOAD', '').split():
        env['LD_PRELOAD'] = (PRELOAD + ' ' + env.get('LD_PRELOAD', '')).strip()
    return env


def _parent_of(pid):
    try:
        with open('/proc/%s/stat' % pid) as f:
            stat = f.read()
    except OSError:
        return None
    # The fields after the command (which may hold spaces) start after the last ')'.
    return int(stat[stat.rindex(')') + 2:].split()[1])  # state ppid


def descendants(roots):
    """`roots` and every process below them (roslaunch starts each node in a session of its
    own, so the process tree, not the session, is what holds them all)."""
    children = {}
    for p in os.listdir('/proc'):
        if p.isdigit():
            children.setdefault(_parent_of(p), []).append(int(p))
    found, todo = set(), list(roots)
    while todo:
        pid = todo.pop()
        if pid not in found:
            found.add(pid)
            todo.extend(children.get(pid, []))
    return sorted(found)


def _socket_inodes(pid):
    inodes = set()
    try:
        for fd in os.listdir('/proc/%d/fd' % pid):
            try:
                target = os.readlink('/proc/%d/fd/%s' % (pid, fd))
            except OSError:
                continue
            if target.startswith('socket:['):
                inodes.add(target[8:-1])
    except OSError:
        pass
    return inodes


def _address(hex_addr, family):
    raw = bytes.fromhex(hex_addr)
    if family == socket.AF_INET:
        return socket.inet_ntop(family, struct.pack('<I', struct.unpack('>I', raw)[0]))
    return socket.inet_ntop(family, b''.join(struct.pack('<I', w) for w in struct.unpack('>4I', raw)))


def _listening(path, family):
    """{inode: (address, port)} of the LISTEN sockets in /proc/net/tcp or tcp6."""
    found = {}
    try:
        with open(path) as f:
            next(f)
            for line in f:
                cols = line.split()
                if cols[3] != '0A':  # TCP_LISTEN
                    continue
                addr, port = cols[1].split(':')
                found[cols[9]] = (_address(addr, family), int(port, 16))
    except OSError:
        pass
    return found


def listening_sockets(pids):
    """[{pid, command, address, port}] of every TCP socket the processes `pids` listen on."""
    table = _listening('/proc/net/tcp', socket.AF_INET)
    table.update(_listening('/proc/net/tcp6', socket.AF_INET6))
    out = []
    for pid in pids:
        try:
            with open('/proc/%d/cmdline' % pid, 'rb') as f:
                cmd = [c.decode(errors='replace') for c in f.read().split(b'\0') if c]
        except OSError:
            continue
        for inode in _socket_inodes(pid):
            if inode in table:
                address, port = table[inode]
                name = next((c for c in cmd if c.startswith('__name:=')), None)
                out.append({'pid': pid, 'command': name[8:] if name else ' '.join(cmd[:2]),
                            'address': address, 'port': port})
    return sorted(out, key=lambda s: (s['command'], s['port']))
