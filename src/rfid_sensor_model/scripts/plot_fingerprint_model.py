#!/usr/bin/python3
"""The learned fingerprint likelihoods p(Z = k | d) over the distance d, log scale (like Vorst & Zell, Fig. 2).

usage: plot_fingerprint_model.py <model.yaml> <out.png> [--k 1,2,...] [--max-distance m]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model_files import load_fingerprint_model  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('model')
    parser.add_argument('out')
    parser.add_argument('--k', default='0,1,2,3,5,7,10,15,20', help='numbers of equal tags to draw')
    parser.add_argument('--max-distance', type=float, default=15.0)
    args = parser.parse_args()

    m = load_fingerprint_model(args.model)
    d, table = m['distance'], m['table']
    keep = d <= args.max_distance
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ks = [k for k in (int(v) for v in args.k.split(',')) if k <= m['k_max']]
    colours = plt.cm.viridis(np.linspace(0.0, 0.95, len(ks)))
    for k, colour in zip(ks, colours):
        label = f'k = {k}' if k < m['k_max'] else f'k >= {k}'
        ax.semilogy(d[keep], np.maximum(table[k][keep], 1e-9), label=label, color=colour)
    ax.set_xlabel('distance d between the fingerprints (m)')
    ax.set_ylabel('p(Z = k | d)')
    ax.set_ylim(1e-6, 1.0)
    ax.grid(True, which='both', alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    info = m['info']
    ax.set_title(f"{os.path.basename(args.model)}: {info.get('pairs', '?')} pairs, "
                 f"mean h = {info.get('bandwidth', 0):.3f} m", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f'plot_fingerprint_model: wrote {args.out}')


if __name__ == '__main__':
    main()
