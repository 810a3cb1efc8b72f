"""Map and world files for Python tools.

There is one definition of validity, the C++ loader of aura_cartographer; this module runs its
command-line face, ``aura_map_tool``, and returns what it loaded (metres, radians) as plain
dicts. A refused file raises MapError with every problem the loader found.
"""
import json
import os
import shutil
import subprocess


class MapError(Exception):
    """A map or world file was refused; ``problems`` lists every reason."""

    def __init__(self, path, problems):
        self.path = path
        self.problems = list(problems)
        super().__init__('%s: refused\n  %s' % (path, '\n  '.join(self.problems)))


def find_tool():
    """Path of aura_map_tool: $AURA_MAP_TOOL, the devel space, or PATH."""
    env = os.environ.get('AURA_MAP_TOOL')
    if env:
        return env
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep):
        candidate = os.path.join(prefix, 'lib', 'aura_cartographer', 'aura_map_tool')
        if prefix and os.access(candidate, os.X_OK):
            return candidate
    found = shutil.which('aura_map_tool')
    if found:
        return found
    raise RuntimeError('aura_map_tool not found: build the workspace (./aura build) and source devel/setup.bash')


def _run(args):
    return subprocess.run([find_tool()] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True)


def _problems(stderr):
    lines = [l.strip() for l in stderr.splitlines()]
    return [l for l in lines[1:] if l] or [l for l in lines if l]


def load(path):
    """Load a map or world file; returns its JSON form as a dict (kind: map | world)."""
    if not os.path.exists(path):
        raise MapError(path, ['%s: cannot open the file' % path])
    res = _run(['dump', path])
    if res.returncode != 0:
        raise MapError(path, _problems(res.stderr))
    return json.loads(res.stdout)


def validate(path):
    """Every problem of a map or world file; an empty list when it is valid."""
    try:
        load(path)
    except MapError as e:
        return e.problems
    return []
