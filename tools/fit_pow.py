"""Fit the polynomial coefficients of the SIMD `pow` in src/lanes/pow.rs.

Run: python3 tools/fit_pow.py   (needs numpy and mpmath)

log2(m) for m in [sqrt(1/2), sqrt(2)) as t * P(t), t = m - 1, and 2^f for f in [-1/2, 1/2] as Q(f),
each minimax in relative error (Remez on the error's extrema), coefficients rounded to f32, and the
error measured by evaluating Horner's rule in f32 with fused multiply-adds.
"""
import numpy as np
import mpmath as mp

mp.mp.dps = 40


def remez(f, a, b, deg, weight, iters=30):
    # Start from Chebyshev nodes; solve for p and the levelled error E; move nodes to error extrema.
    n = deg + 2
    xs = [mp.mpf((a + b) / 2) + mp.mpf((b - a) / 2) * mp.cos(mp.pi * k / (n - 1)) for k in range(n)]
    xs = sorted(xs)
    for _ in range(iters):
        A = mp.matrix(n, n)
        rhs = mp.matrix(n, 1)
        for i, x in enumerate(xs):
            for j in range(deg + 1):
                A[i, j] = x ** j
            A[i, deg + 1] = (-1) ** i / weight(x)
            rhs[i] = f(x)
        sol = mp.lu_solve(A, rhs)
        c = [sol[j] for j in range(deg + 1)]
        err = lambda x: (f(x) - sum(c[j] * x ** j for j in range(deg + 1))) * weight(x)
        grid = [a + (b - a) * mp.mpf(k) / 4000 for k in range(4001)]
        vals = [err(x) for x in grid]
        ext = [grid[0]]
        for k in range(1, len(grid) - 1):
            if (vals[k] - vals[k - 1]) * (vals[k + 1] - vals[k]) <= 0:
                ext.append(grid[k])
        ext.append(grid[-1])
        if len(ext) != n:
            break
        xs = ext
    return c


def horner32(c, x):
    x = np.float32(x)
    acc = np.float32(c[-1])
    for cj in reversed(c[:-1]):
        acc = np.float32(np.float64(acc) * np.float64(x) + np.float64(cj))
    return acc


def show(name, c):
    print(name, ", ".join(repr(float(np.float32(float(v)))) for v in c))


lo, hi = mp.sqrt(0.5) - 1, mp.sqrt(2) - 1
for deg in (5, 6, 7, 8):
    f = lambda t: mp.log(1 + t, 2) / t if t != 0 else 1 / mp.log(2)
    c = remez(f, lo, hi, deg, lambda t: 1 / abs(f(t)))
    c32 = [float(np.float32(float(v))) for v in c]
    worst = 0.0
    for t in np.linspace(float(lo), float(hi), 200001, dtype=np.float64):
        t32 = np.float32(t)
        if t32 == 0:
            continue
        got = np.float64(np.float32(np.float64(horner32(c32, t32)) * np.float64(t32)))
        ref = float(mp.log(1 + mp.mpf(float(t32)), 2))
        worst = max(worst, abs(got - ref) / abs(ref))
    print(f"log2 deg {deg}: max rel err {worst:.3e} ({worst / 2**-24:.2f} ulp)")
    show(f"  LOG2_{deg}", c32)

for deg in (4, 5, 6):
    f = lambda x: mp.power(2, x)
    c = remez(f, mp.mpf(-0.5), mp.mpf(0.5), deg, lambda x: 1 / f(x))
    c32 = [float(np.float32(float(v))) for v in c]
    worst = 0.0
    for x in np.linspace(-0.5, 0.5, 200001):
        x32 = np.float32(x)
        got = np.float64(horner32(c32, x32))
        ref = float(mp.power(2, mp.mpf(float(x32))))
        worst = max(worst, abs(got - ref) / ref)
    print(f"exp2 deg {deg}: max rel err {worst:.3e} ({worst / 2**-24:.2f} ulp)")
    show(f"  EXP2_{deg}", c32)
