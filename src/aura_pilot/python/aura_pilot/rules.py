"""The pilot's rule base (Ch. IV §6.2; digest ch5 §1.2), ROS-free.

At the start of each leg the pilot builds a fact base from the leg (terrain, kind of way, width,
length, transition zone, first or last leg) and from short-term memory (obstacles seen along
it), and a small rule base with a primitive inference engine maps the facts to parameterised
motor and perceptual schemas taken from templates (L2053). The rules live in a YAML file
(`config/pilot_rules.yaml`), not in code:

    terrain_kinds: {tile: hall, concrete: sidewalk, gravel: path, grass: open, parking: open}
    rules:
      - name: words a person can read
        if: {kind: [sidewalk, path], last_leg: false, width_below: 2.0}   # all must hold; {} always
        add:                                                               # SI templates
          - {id: path, schema: stay_on_path, params: {width: $leg_width, yield: 1}}
        remove: [ahead]                                                    # ids to drop (mutual exclusion)

Every rule whose condition holds fires, in file order; a later rule's SI replaces an earlier one
with the same id, and `remove` drops ids added before it. A condition key is a fact name with a
value or a list of allowed values, or a numeric fact with `_below` / `_above`. Parameter values
are numbers or `$fact` (a numeric fact, e.g. `$leg_width`, optionally `$leg_width*0.8`).

A bad rule file is refused whole with the file, the rule and the field named.
"""
import math

import yaml

KINDS = ('hall', 'sidewalk', 'path', 'road', 'open', 'doorway')
SCHEMAS = ('move_ahead', 'move_to_goal', 'avoid_static_obstacle', 'avoid_moving_obstacle', 'stay_on_path', 'noise',
           'follow_the_leader', 'temporal_delay', 'find_landmark')
# Perceptual schemas the pilot instantiates itself, one SI per landmark the leg's meadows can see
# (L3299-3307), for the vision process rather than the motor schema manager.
PERCEPTUAL = ('find_landmark',)
PERCEPTS = ('', 'sonar', 'encoder', 'odometry', 'find_obstacle')
FACTS = ('terrain', 'kind', 'leg_width', 'leg_length', 'leg_heading', 'crosses_transition_zone', 'first_leg',
         'last_leg', 'obstacles_seen', 'leg_index', 'local_detour', 'stalled', 'landmarks_near', 'goal_kind')
NUMERIC = ('leg_width', 'leg_length', 'leg_heading', 'obstacles_seen', 'leg_index')


class RuleError(ValueError):
    pass


class RuleBase:
    def __init__(self, terrain_kinds, rules, source='<rules>'):
        self.terrain_kinds = terrain_kinds
        self.rules = rules
        self.source = source

    # --- facts ---------------------------------------------------------------------------
    def facts(self, leg, index, count, obstacles_seen=0, local_detour=False, stalled=False, landmarks_near=0, goal_kind='point'):
        """The fact base of one leg. leg: dict with start, end (x, y in m), terrain, width,
        length, crosses_transition_zone. local_detour: the leg is part of a local path
        reorientation round what blocked a leg of the global route (L2057-2063). stalled: move-robot
        reports the robot stalled on this leg (Fig. 50's plateau, L2265-2272). landmarks_near: how many
        LTM landmarks lie within sight of the leg (L1066-1145: "watch for landmarks"). goal_kind:
        'door' (the route ends at a place named a door), 'place' (another named place) or
        'point'."""
        terrain = leg.get('terrain', '')
        first = terrain.split('|')[0]
        kind = self.terrain_kinds.get(first, 'open')
        (x0, y0), (x1, y1) = leg['start'], leg['end']
        return {
            'terrain': terrain,
            'kind': kind,
            'leg_width': float(leg.get('width', 0.0)),
            'leg_length': float(leg.get('length', math.hypot(x1 - x0, y1 - y0))),
            'leg_heading': math.atan2(y1 - y0, x1 - x0),
            'crosses_transition_zone': bool(leg.get('crosses_transition_zone', False)),
            'first_leg': index == 0,
            'last_leg': index == count - 1,
            'obstacles_seen': int(obstacles_seen),
            'leg_index': index,
            'local_detour': bool(local_detour),
            'stalled': bool(stalled),
            'landmarks_near': int(landmarks_near),
            'goal_kind': str(goal_kind),
        }

    # --- inference -----------------------------------------------------------------------
    def choose(self, facts):
        """(SIs in order of first addition, names of the rules that fired)."""
        chosen, order, fired = {}, [], []
        for r in self.rules:
            if not all(_holds(k, v, facts) for k, v in r['if'].items()):
                continue
            fired.append(r['name'])
            for sid in r['remove']:
                chosen.pop(sid, None)
            for t in r['add']:
                si = dict(t)
                si['params'] = {k: _value(v, facts) for k, v in t['params'].items()}
                if si['id'] not in order:
                    order.append(si['id'])
                chosen[si['id']] = si
        return [chosen[i] for i in order if i in chosen], fired


def _holds(key, want, facts):
    if key.endswith('_below'):
        return facts[key[:-6]] < want
    if key.endswith('_above'):
        return facts[key[:-6]] > want
    v = facts[key]
    return v in want if isinstance(want, list) else v == want


def _value(v, facts):
    if isinstance(v, str):
        name, _, scale = v[1:].partition('*')
        return facts[name] * (float(scale) if scale else 1.0)
    return float(v)


def load(path):
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise RuleError('%s: cannot read the rule base: %s' % (path, e))
    return parse(doc, path)


def parse(doc, source='<rules>'):
    def bad(where, rule):
        raise RuleError('%s: %s: %s' % (source, where, rule))
    if not isinstance(doc, dict):
        bad('top level', 'must be a mapping with terrain_kinds and rules')
    unknown = set(doc) - {'terrain_kinds', 'rules'}
    if unknown:
        bad(', '.join(sorted(unknown)), 'unknown key (allowed: terrain_kinds, rules)')
    kinds = doc.get('terrain_kinds') or {}
    if not isinstance(kinds, dict):
        bad('terrain_kinds', 'must map terrain names to kinds')
    for t, k in kinds.items():
        if k not in KINDS:
            bad('terrain_kinds.%s' % t, "kind '%s' is not one of %s" % (k, ', '.join(KINDS)))
    rules_in = doc.get('rules')
    if not isinstance(rules_in, list) or not rules_in:
        bad('rules', 'must be a non-empty list')
    rules = []
    for i, r in enumerate(rules_in):
        where = 'rules[%d]' % i
        if not isinstance(r, dict) or 'name' not in r:
            bad(where, 'each rule is a mapping with a name')
        where = "rules[%d] '%s'" % (i, r['name'])
        extra = set(r) - {'name', 'if', 'add', 'remove'}
        if extra:
            bad(where, 'unknown key %s (allowed: name, if, add, remove)' % ', '.join(sorted(extra)))
        cond = r.get('if') or {}
        if not isinstance(cond, dict):
            bad(where + '.if', 'must be a mapping of facts')
        for k, v in cond.items():
            base = k[:-6] if k.endswith(('_below', '_above')) else k
            if base not in FACTS:
                bad('%s.if.%s' % (where, k), 'unknown fact (facts: %s)' % ', '.join(FACTS))
            if k != base and (base not in NUMERIC or not isinstance(v, (int, float)) or isinstance(v, bool)):
                bad('%s.if.%s' % (where, k), 'a _below/_above test takes a numeric fact and a number')
            if base == 'kind':
                for kv in (v if isinstance(v, list) else [v]):
                    if kv not in KINDS:
                        bad('%s.if.kind' % where, "'%s' is not one of %s" % (kv, ', '.join(KINDS)))
        add = r.get('add') or []
        if not isinstance(add, list):
            bad(where + '.add', 'must be a list of SI templates')
        templates = []
        for j, t in enumerate(add):
            tw = '%s.add[%d]' % (where, j)
            if not isinstance(t, dict) or 'id' not in t or 'schema' not in t:
                bad(tw, 'an SI template needs id and schema')
            extra = set(t) - {'id', 'schema', 'params', 'perceptual_schema', 'certainty_threshold'}
            if extra:
                bad(tw, 'unknown key %s' % ', '.join(sorted(extra)))
            if t['schema'] not in SCHEMAS:
                bad(tw + '.schema', "'%s' is not one of %s" % (t['schema'], ', '.join(SCHEMAS)))
            if t.get('perceptual_schema', '') not in PERCEPTS:
                bad(tw + '.perceptual_schema', "'%s' is not one of %s" % (t['perceptual_schema'], ', '.join(PERCEPTS)))
            th = t.get('certainty_threshold', 0.0)
            if not isinstance(th, (int, float)) or not 0.0 <= th < 1.0:
                bad(tw + '.certainty_threshold', 'must be a number in [0, 1)')
            params = t.get('params') or {}
            if not isinstance(params, dict):
                bad(tw + '.params', 'must be a mapping of parameter names to numbers or $facts')
            for pk, pv in params.items():
                if isinstance(pv, str):
                    name, _, scale = pv[1:].partition('*') if pv.startswith('$') else ('', '', '')
                    ok = pv.startswith('$') and name in NUMERIC
                    try:
                        float(scale or 1)
                    except ValueError:
                        ok = False
                    if not ok:
                        bad('%s.params.%s' % (tw, pk), "'%s' is neither a number nor $numeric_fact[*k]" % pv)
                elif not isinstance(pv, (int, float)) or isinstance(pv, bool) or not math.isfinite(pv):
                    bad('%s.params.%s' % (tw, pk), 'must be a finite number')
            templates.append({'id': str(t['id']), 'schema': t['schema'], 'params': params,
                              'perceptual_schema': t.get('perceptual_schema', ''),
                              'certainty_threshold': float(th)})
        remove = r.get('remove') or []
        if not isinstance(remove, list):
            bad(where + '.remove', 'must be a list of SI ids')
        rules.append({'name': str(r['name']), 'if': cond, 'add': templates, 'remove': [str(x) for x in remove]})
    return RuleBase(kinds, rules, source)
