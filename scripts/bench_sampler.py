"""Compare our sampler's design with scipy and SMT on what a metamodel needs.

Usage: bench_sampler.py OURS_DIR N [N ...]; OURS_DIR holds ours-N.csv written by
`examples/export_unit_points.rs`. Criteria on the continuous coordinates (d = their count):
phi_p (p = 50, Euclidean, Morris & Mitchell), minimum distance, centred L2 discrepancy
(scipy `qmc.discrepancy(method="CD")`), Latin (every column one point per stratum); and the
mixed criterion (continuous + categorical, mismatch = 1) with the same level columns
appended to every competitor as a balanced random assignment.
"""
import sys, time
import numpy as np
from scipy.stats import qmc
from scipy.spatial.distance import pdist

P = 50.0


def phi_p(x):
    d = pdist(x)
    dmin = d.min()
    return (np.sum((d / dmin) ** -P)) ** (1 / P) / dmin, dmin


def mixed(xc, lv):
    d2 = pdist(xc, "sqeuclidean") + pdist(lv, "hamming") * lv.shape[1]
    d = np.sqrt(d2)
    dmin = d.min()
    return (np.sum((d / dmin) ** -P)) ** (1 / P) / dmin, dmin


def latin(x):
    n = x.shape[0]
    s = np.floor(np.clip(x, 0, 1 - 1e-12) * n).astype(int)
    return all(len(set(s[:, k])) == n for k in range(x.shape[1]))


def balanced_levels(n, counts, rng):
    cols = []
    for k in counts:
        c = np.arange(n) % k
        rng.shuffle(c)
        cols.append(c)
    return np.array(cols).T


def load(path):
    with open(path) as f:
        counts = [int(v) for v in f.readline().split()[1:]]
        head = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=2)
    dc = sum(1 for h in head if h.startswith("c"))
    return data[:, :dc], data[:, dc:], counts


def main():
    ours_dir = sys.argv[1]
    ns = [int(v) for v in sys.argv[2:]]
    print(f"{'n':>5} {'method':<22} {'phi_p':>9} {'min d':>7} {'CD2':>9} {'latin':>5} "
          f"{'mixed phi_p':>11} {'mixed min d':>11} {'s':>7}")
    for n in ns:
        xc, lv, counts = load(f"{ours_dir}/ours-{n}.csv")
        d = xc.shape[1]
        rng = np.random.default_rng(n)
        rows = [("ours (dag)", xc, lv, None)]
        t = time.time()
        rows.append(("scipy LHS random-cd", qmc.LatinHypercube(d=d, optimization="random-cd", seed=n).random(n), None, time.time() - t))
        t = time.time()
        sob = qmc.Sobol(d=d, scramble=True, seed=n).random(n)
        rows.append(("scipy Sobol scrambled", sob, None, time.time() - t))
        t = time.time()
        best = None
        for k in range(20):
            x = qmc.LatinHypercube(d=d, seed=1000 * n + k).random(n)
            v = phi_p(x)[0]
            if best is None or v < best[0]:
                best = (v, x)
        rows.append(("best of 20 random LHS", best[1], None, time.time() - t))
        try:
            from smt.sampling_methods import LHS
            t = time.time()
            ese = LHS(xlimits=np.array([[0.0, 1.0]] * d), criterion="ese", seed=n)(n)
            rows.append(("SMT LHS ese", ese, None, time.time() - t))
        except Exception as e:  # pragma: no cover
            print(f"SMT failed at n={n}: {e}")
        for name, x, l, secs in rows:
            if l is None:
                l = balanced_levels(n, counts, rng)
            ph, dm = phi_p(x)
            cd = qmc.discrepancy(x, method="CD")
            mp, md = mixed(x, l)
            st = "-" if secs is None else f"{secs:.1f}"
            print(f"{n:>5} {name:<22} {ph:9.4f} {dm:7.4f} {cd:9.5f} {str(latin(x)):>5} "
                  f"{mp:11.4f} {md:11.4f} {st:>7}")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
