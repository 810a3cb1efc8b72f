#!/usr/bin/env python3
"""Writes launch/aura.rviz, the rviz configuration of the whole system (24 sonar displays are
too many to keep by hand). Run it after changing what rviz should show: tools/make_rviz.py"""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def display(cls, name, enabled=True, **fields):
    d = {'Class': cls, 'Name': name, 'Enabled': enabled}
    d.update(fields)
    return d


def emit(value, indent):
    pad = ' ' * indent
    out = []
    if isinstance(value, dict):
        for k, v in value.items():
            if isinstance(v, (dict, list)):
                out.append('%s%s:' % (pad, plain(k)))
                out.extend(emit(v, indent + 2))
            else:
                out.append('%s%s: %s' % (pad, plain(k), scalar(v)))
    else:
        for item in value:
            if isinstance(item, (dict, list)):
                lines = emit(item, indent + 2)
                lines[0] = pad + '- ' + lines[0].lstrip()
                out.extend(lines)
            else:
                out.append('%s- %s' % (pad, scalar(item)))
    return out


def scalar(v):
    if isinstance(v, bool):
        return 'true' if v else 'false'
    if v is None:
        return '~'
    if v == '':
        return '""'
    return plain(v) if isinstance(v, str) else str(v)


def plain(text):
    """A string as YAML reads it back: quoted when a plain scalar would end or mean otherwise
    (': ' starts a mapping, ' #' a comment; a leading indicator changes its kind)."""
    if ': ' in text or ' #' in text or text.endswith(':') or text[:1] in '!&*-?[]{}|>\'"%@`,#':
        return '"%s"' % text.replace('\\', '\\\\').replace('"', '\\"')
    return text


def config():
    """The configuration as a dict, in the order rviz shows it."""
    sonars = [display('rviz/Range', 'sonar_%02d' % i, Topic='sonar/sonar_%02d' % i, Color='255; 200; 0',
                      Alpha=0.08, **{'Buffer Length': 1, 'Queue Size': 10}) for i in range(24)]
    displays = [
        display('rviz/Grid', 'Grid', **{'Reference Frame': 'map', 'Cell Size': 1, 'Plane Cell Count': 120,
                                         'Color': '160; 160; 164', 'Alpha': 0.25, 'Line Style': {'Value': 'Lines'}}),
        display('rviz/MarkerArray', 'World (drv_sim)', **{'Marker Topic': 'drv_sim/world', 'Queue Size': 10}),
        display('rviz/MarkerArray', 'Moving obstacles', **{'Marker Topic': 'drv_sim/moving_obstacles',
                                                           'Queue Size': 10}),
        display('rviz/Map', 'STM occupancy grid (cartographer)', Topic='aura/stm/occupancy', Alpha=0.6,
                **{'Color Scheme': 'map', 'Draw Behind': False}),
        display('rviz/MarkerArray', 'Meadow map (cartographer)', **{'Marker Topic': 'aura/meadows',
                                                                    'Queue Size': 10}),
        display('rviz/InteractiveMarkers', 'Map editor (edit:=true)', **{'Update Topic': 'aura_map_editor/update',
                                                                         'Show Descriptions': True, 'Show Axes': False}),
        display('rviz/RobotModel', 'DRV', **{'Robot Description': 'robot_description', 'TF Prefix': '',
                                             'Alpha': 1, 'Visual Enabled': True, 'Collision Enabled': False}),
        display('rviz/Path', 'Global path (navigator)', Topic='aura/global_path', Color='30; 60; 230', Alpha=1,
                **{'Line Style': 'Billboards', 'Line Width': 0.12, 'Buffer Length': 1}),
        display('rviz/MarkerArray', 'Route (navigator)', **{'Marker Topic': 'aura/route_markers', 'Queue Size': 10}),
        display('rviz/MarkerArray', 'Pilot decision (pilot)', **{'Marker Topic': 'aura/pilot/markers', 'Queue Size': 10}),
        display('rviz/MarkerArray', 'Schema vectors (motor schema manager)', **{'Marker Topic': 'aura/schema_markers',
                                                                                'Queue Size': 10}),
        display('rviz/MarkerArray', 'Perceived obstacles and doors (sonar processor)',
                **{'Marker Topic': 'aura/perception_markers', 'Queue Size': 10}),
        display('rviz/MarkerArray', 'Spatial uncertainty map (uncertainty manager)',
                **{'Marker Topic': 'aura/sum/markers', 'Queue Size': 10}),
        display('rviz/Image', 'Camera, windows and lines (landmark finder)',
                **{'Image Topic': 'aura/vision/debug_image', 'Transport Hint': 'raw', 'Queue Size': 2,
                   'Normalize Range': True, 'Max Value': 1, 'Min Value': 0, 'Median window': 5, 'Unreliable': False}),
        display('rviz/Path', 'True path', Topic='drv_sim/true_path', Color='0; 200; 0', Alpha=1,
                **{'Line Style': 'Billboards', 'Line Width': 0.05, 'Buffer Length': 1}),
        display('rviz/Path', 'Odometry path', Topic='drv_sim/odom_path', Color='230; 40; 40', Alpha=1,
                **{'Line Style': 'Billboards', 'Line Width': 0.05, 'Buffer Length': 1}),
        display('rviz/Group', 'Sonar ring', Displays=sonars),
        display('rviz/TF', 'TF', enabled=False, **{'Show Names': False, 'Marker Scale': 0.5}),
    ]
    return {
        'Panels': [
            {'Class': 'rviz/Displays', 'Name': 'Displays', 'Help Height': 0, 'Tree Height': 600},
        ],
        'Visualization Manager': {
            'Class': '', 'Displays': displays, 'Enabled': True,
            'Global Options': {'Background Color': '48; 48; 48', 'Fixed Frame': 'map', 'Frame Rate': 30},
            'Name': 'root',
            'Tools': [{'Class': 'rviz/Interact', 'Hide Inactive Objects': True}, {'Class': 'rviz/MoveCamera'},
                      {'Class': 'rviz/Select'}, {'Class': 'rviz/Measure'},
                      {'Class': 'rviz/SetInitialPose', 'Topic': 'initialpose'},
                      {'Class': 'rviz/SetGoal', 'Topic': 'move_base_simple/goal'}],
            'Value': True,
            'Views': {'Current': {'Class': 'rviz/Orbit', 'Name': 'Current View', 'Target Frame': 'base_link',
                                  'Distance': 22, 'Pitch': 1.1, 'Yaw': 3.6, 'Focal Point': '0; 0; 0',
                                  'Near Clip Distance': 0.01}, 'Saved': None},
        },
        'Window Geometry': {'Width': 1400, 'Height': 900, 'Displays': {'collapsed': False},
                            'Camera, windows and lines (landmark finder)': {'collapsed': False},
                            'Hide Left Dock': False, 'Hide Right Dock': True},
    }


def text():
    return '# Generated by tools/make_rviz.py; edit that, then run it.\n' + '\n'.join(emit(config(), 0)) + '\n'


def main():
    path = os.path.join(ROOT, 'launch', 'aura.rviz')
    with open(path, 'w') as f:
        f.write(text())
    print(path)


if __name__ == '__main__':
    main()
