#!/usr/bin/python3
"""Draws what aura_localization_experiment wrote (DIR/experiment.json):
  DIR/fig103.png  the four images of Ch. VIII §4: for each, the uncertainty map before (grey) and
                  after (blue) its reduction, the wedge drawn from the most likely point, the true
                  pose (a black arrow) and the landmark used (the text's Fig. 103, maps a-h);
  DIR/fig79_80.png  the Ch. VII simulations: the map growing move after move without recognition
                  (Fig. 79) and with it (Fig. 80), pruned by a building edge and a lamppost;
  DIR/table.md    the areas and wedge widths, before and after, in a table.
    tools/plot_localization_experiment.py DIR"""
import json
import math
import os
import sys

FT = 0.3048


def wedge(ax, r, length, colour, alpha):
    import numpy as np
    lo, hi = r['heading'] - r['cw'], r['heading'] + r['ccw']
    a = np.linspace(lo, hi, 24)
    cx, cy = r['center']
    xs = [cx] + [cx + length * math.cos(t) for t in a] + [cx]
    ys = [cy] + [cy + length * math.sin(t) for t in a] + [cy]
    ax.fill(xs, ys, color=colour, alpha=alpha, lw=0)


def polygon(ax, r, colour, lw, fill=None):
    p = r['polygon'] + r['polygon'][:1]
    ax.plot([q[0] for q in p], [q[1] for q in p], color=colour, lw=lw)
    if fill:
        ax.fill([q[0] for q in p], [q[1] for q in p], color=fill, alpha=0.25, lw=0)


def main():
    d = sys.argv[1]
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    e = json.load(open(os.path.join(d, 'experiment.json')))
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.6))
    rows = ['| image | at | landmark | area before (ft²) | after | wedge before (°) | after | bearing error (°) | truth held |',
            '|---|---|---|---|---|---|---|---|---|']
    for ax, im in zip(axes, e['images']):
        b, a = im['before'], im['after']
        wedge(ax, b, 1.2, '#999999', 0.25)
        wedge(ax, a, 1.2, '#1f77b4', 0.35)
        polygon(ax, b, '#777777', 1.0)
        polygon(ax, a, '#1f77b4', 1.6, '#1f77b4')
        tx, ty, th = im['truth']
        ax.annotate('', xy=(tx + 0.5 * math.cos(th), ty + 0.5 * math.sin(th)), xytext=(tx, ty),
                    arrowprops=dict(arrowstyle='->', color='black', lw=1.5))
        ax.set_aspect('equal')
        ax.set_title('image %d at %g ft: %s\n%s; wedge %.1f° → %.1f°' % (
            im['image'], im['at_ft'], im['landmark'], im['outcome'], math.degrees(b['cw'] + b['ccw']),
            math.degrees(a['cw'] + a['ccw'])), fontsize=8)
        ax.tick_params(labelsize=7)
        err = math.degrees(im['bearing'] - im['true_bearing']) if im['found'] else float('nan')
        rows.append('| %d | %g ft | %s | %.2f | %.2f | %.2f | %.2f | %s | %s |' % (
            im['image'], im['at_ft'], im['landmark'], b['area_ft2'], a['area_ft2'], math.degrees(b['cw'] + b['ccw']),
            math.degrees(a['cw'] + a['ccw']), '%.2f' % err if im['found'] else 'not found',
            'yes' if im['contains_truth_after'] else 'no'))
    fig.suptitle('Ch. VIII §4, Fig. 103: the uncertainty map before (grey) and after (blue) each reduction, '
                 'k = %g, start ±1 ft and ±%g°; the true pose in black (m, map frame)' % (e['k_sigma'], e['heading_tolerance_deg']),
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(d, 'fig103.png'), dpi=110)
    plt.close(fig)
    win = next(im['windows'] for im in e['images'] if 'windows' in im)
    rows += ['', 'Fig. 104: the windows at image 3 (pixels², 256 × 256 image)', '',
             '| landmark | unpruned | pruned |', '|---|---|---|']
    rows += ['| %s | %.0f | %.0f |' % (w['landmark'], w['area_before_px'], w['area_after_px']) for w in win]

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(14, 6))
    moves = e['chapter7']['moves']
    for i, m in enumerate(moves):
        polygon(a1, m['without'], plt.cm.viridis(i / len(moves)), 1.2)
        a1.plot(m['truth'][0], m['truth'][1], 'k.', ms=4)
        polygon(a2, m['with_before'], '#999999', 0.8)
        polygon(a2, m['with_after'], plt.cm.viridis(i / len(moves)), 1.4, '#1f77b4' if m['landmark'] else None)
        if m['landmark']:
            c = m['with_after']['center']
            a2.annotate(m['landmark'], xy=c, fontsize=7)
        a2.plot(m['truth'][0], m['truth'][1], 'k.', ms=4)
    a1.set_title('Fig. 79: five turn-and-runs without recognition (area %.0f ft² at the end)' % moves[-1]['without']['area_ft2'],
                 fontsize=9)
    a2.set_title('Fig. 80: the same moves, pruned by a building edge and a lamppost (%.0f ft²)' % moves[-1]['with_after']['area_ft2'],
                 fontsize=9)
    for a in (a1, a2):
        a.set_aspect('equal')
        a.set_xlabel('x (m)')
        a.set_ylabel('y (m)')
    fig.tight_layout()
    fig.savefig(os.path.join(d, 'fig79_80.png'), dpi=110)
    plt.close(fig)
    rows += ['', 'Figs. 79-80: area (ft²) and wedge (°) after each move', '',
             '| move | turn, run | without | wedge | with | wedge | landmark |', '|---|---|---|---|---|---|---|']
    for i, m in enumerate(moves):
        rows.append('| %d | %g°, %g ft | %.1f | %.1f | %.1f | %.1f | %s |' % (
            i + 1, m['turn_deg'], m['run_ft'], m['without']['area_ft2'], math.degrees(m['without']['cw'] + m['without']['ccw']),
            m['with_after']['area_ft2'], math.degrees(m['with_after']['cw'] + m['with_after']['ccw']), m['landmark'] or ''))
    with open(os.path.join(d, 'table.md'), 'w') as f:
        f.write('\n'.join(rows) + '\n')
    print('wrote %s/fig103.png, fig79_80.png and table.md' % d)


if __name__ == '__main__':
    sys.exit(main())
