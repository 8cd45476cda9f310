#!/usr/bin/python3
# Order-search's screening estimates against refine's exact flight on the tiny set (issue #37 part 2): per instance,
# the rank correlation (Spearman, scipy) of each estimate with the exact flight over all orders, and how much slower
# the order each estimate ranks first flies than the fastest; then the medians, the CPU and the point-mass
# estimate's ratio to the exact flight. Reads results/exact-flight-orders.csv and results/exact-flight-estimates.csv
# (bench/exact_flight.sh orders, estimates). Run with Debian's /usr/bin/python3.
import csv, sys
from scipy.stats import spearmanr
import numpy as np
ex = {}
for r in csv.DictReader(open('results/exact-flight-orders.csv')):
    if r['exact_verified'] == '1': ex[(r['instance'], r['order'])] = float(r['exact_s'])
rows = {}
for r in csv.DictReader(open('results/exact-flight-estimates.csv')):
    k = (r['instance'], r['order'])
    if k in ex: rows.setdefault(r['instance'], []).append((ex[k], float(r['sketch_s']), float(r['coarse_s']), float(r['point_mass_s']), float(r['cpu_coarse_s']), float(r['cpu_point_mass_s'])))
print("instance orders | spearman sketch coarse pm | regret% of top1 sketch coarse pm | pm/exact median")
agg = {1: [], 2: [], 3: []}; reg = {1: [], 2: [], 3: []}; cpu = [[], []]; ratio = []; below = 0
for inst, rs in sorted(rows.items(), key=lambda x: int(x[0].split('-')[0][4:])):
    a = np.array(rs)
    best = a[:, 0].min()
    out = [inst, len(rs)]
    for j in (1, 2, 3):
        rho = spearmanr(a[:, 0], a[:, j]).correlation if len(rs) > 2 else float('nan')
        agg[j].append(rho)
        pick = a[np.argmin(a[:, j]), 0]
        reg[j].append(100 * (pick / best - 1))
    cpu[0] += list(a[:, 4]); cpu[1] += list(a[:, 5]); ratio += list(a[:, 3] / a[:, 0]); below += int((a[:, 3] < a[:, 0] - 1e-6).sum())
    print(inst, len(rs), ' '.join('%.3f' % agg[j][-1] for j in (1, 2, 3)), '|', ' '.join('%.2f' % reg[j][-1] for j in (1, 2, 3)), '| %.3f' % np.median(a[:, 3] / a[:, 0]))
big = [i for i, (k, v) in enumerate(sorted(rows.items(), key=lambda x: int(x[0].split('-')[0][4:]))) if len(v) >= 12]
print('median spearman (instances of >= 12 orders):', ['%.3f' % np.median([agg[j][i] for i in big]) for j in (1, 2, 3)])
print('mean regret % of the estimate\'s first order:', ['%.3f' % np.mean(reg[j]) for j in (1, 2, 3)], 'max', ['%.2f' % max(reg[j]) for j in (1, 2, 3)])
print('median cpu coarse %.4f s, point mass %.5f s; pm/exact median %.3f range %.3f-%.3f; pm below exact: %d of %d' % (np.median(cpu[0]), np.median(cpu[1]), np.median(ratio), min(ratio), max(ratio), below, len(ratio)))
