#!/usr/bin/python3
"""Slices of a learned antenna model: detection rate p(d) and mean RSS over x/y at several heights z in the
antenna frame (like Liu, Koch & Zell, Fig. 1).

usage: plot_antenna_model.py <model.yaml> <out.png> [--z z1,z2,...] [--title text]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model_files import load_antenna_model  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('model')
    parser.add_argument('out')
    parser.add_argument('--z', default='-1.0,-0.5,0.0,0.5,1.0', help='heights in the antenna frame (m), 3D models')
    parser.add_argument('--title', default=None)
    args = parser.parse_args()

    m = load_antenna_model(args.model)
    nx, ny, nz = m['cells']
    lo, size = m['min_corner'], m['cell_size']
    extent = [lo[0], lo[0] + nx * size[0], lo[1], lo[1] + ny * size[1]]
    if m['dims'] == 2 or nz == 1:
        slices = [(0, None)]
    else:
        slices = []
        for z in (float(v) for v in args.z.split(',')):
            iz = int(np.floor((z - lo[2]) / size[2]))
            if 0 <= iz < nz:
                slices.append((iz, lo[2] + (iz + 0.5) * size[2]))
    has_rss = 'rss_mean' in m
    columns = 2 if has_rss else 1
    height = 2.9 * len(slices) + 0.4
    fig, axes = plt.subplots(len(slices), columns, figsize=(5.2 * columns, height), squeeze=False)
    for row, (iz, zc) in enumerate(slices):
        label = '2D model' if zc is None else f'z = {zc:+.2f} m'
        ax = axes[row][0]
        im = ax.imshow(m['p_detect'][iz], origin='lower', extent=extent, vmin=0.0, vmax=1.0, cmap='viridis',
                       aspect='equal', interpolation='nearest')
        ax.set_title(f'detection rate p(d), {label}', fontsize=9)
        fig.colorbar(im, ax=ax, fraction=0.035)
        if has_rss:
            ax = axes[row][1]
            rss = m['rss_mean'][iz].copy()
            # Only where the antenna actually detected tags: elsewhere the mean is the prior's.
            if 'detections' in m:
                rss[m['detections'][iz] < 1] = np.nan
            else:
                rss[m['p_detect'][iz] < 0.05] = np.nan
            im = ax.imshow(rss, origin='lower', extent=extent, vmin=-80, vmax=-35, cmap='inferno',
                           aspect='equal', interpolation='nearest')
            ax.set_title(f'mean RSS (dBm), {label}', fontsize=9)
            fig.colorbar(im, ax=ax, fraction=0.035)
        for ax in axes[row]:
            ax.plot([0], [0], marker='>', color='red', markersize=8)  # the antenna, boresight along +x
            ax.set_xlabel('x (m, boresight)', fontsize=8)
            ax.set_ylabel('y (m)', fontsize=8)
            ax.tick_params(labelsize=7)
    info = m['info']
    title = args.title or f"{os.path.basename(args.model)}: {m['dims']}D {m['type']} model, " \
                          f"{info.get('observations', '?')} observations, antennas {info.get('antennas', '?')}"
    fig.suptitle(title, fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.4 / height))
    fig.savefig(args.out, dpi=110)
    print(f'plot_antenna_model: wrote {args.out}')


if __name__ == '__main__':
    main()
