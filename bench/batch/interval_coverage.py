#!/usr/bin/env python3
"""How often 95 % intervals of a mean cover the true mean of skewed, non-negative errors (exponential, mean 1):
the Student t interval cut at 0 (what summary.md uses), a percentile bootstrap, and Cox's log-scale interval.
Also Cox's interval on one large sample, where its log-normal assumption shows. Standard library only, seeded.

    python3 bench/batch/interval_coverage.py        # about a minute
"""
import math
import random
import statistics as st

T975 = {1: 12.7062047, 2: 4.30265273, 4: 2.77644511, 9: 2.26215716, 29: 2.04522964}
rng = random.Random(1)


def t_cut(x, t):
    m, h = st.mean(x), t * st.stdev(x) / math.sqrt(len(x))
    return max(0.0, m - h), m + h


def bootstrap(x, _t, b=300):
    means = sorted(st.mean(rng.choices(x, k=len(x))) for _ in range(b))
    return means[int(0.025 * b)], means[int(0.975 * b) - 1]


def cox(x, t):
    y = [math.log(v) for v in x]
    n, s2 = len(y), st.variance(y)
    h = t * math.sqrt(s2 / n + s2 * s2 / (2 * (n - 1)))
    return math.exp(st.mean(y) + s2 / 2 - h), math.exp(st.mean(y) + s2 / 2 + h)


trials = 2000
print("n   t cut at 0  bootstrap  Cox log-scale")
for n in (2, 3, 5, 10, 30):
    hits = [0, 0, 0]
    for _ in range(trials):
        x = [rng.expovariate(1.0) for _ in range(n)]
        for k, interval in enumerate((t_cut, bootstrap, cox)):
            low, high = interval(x, T975[n - 1])
            hits[k] += low <= 1.0 <= high
    print("%-3d %-11.3f %-10.3f %.3f" % ((n,) + tuple(h / trials for h in hits)))
x = [rng.expovariate(1.0) for _ in range(2000)]
print("n = 2000: sample mean %.3f, Cox [%.3f, %.3f], t [%.3f, %.3f]" % ((st.mean(x),) + cox(x, 1.9612) + t_cut(x, 1.9612)))
