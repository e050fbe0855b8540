#!/usr/bin/env python3
"""Which texture lookups can cover the quintic box spline's 32 sites (Shaders/vtkBCCReconstructionBoxSpline.glsl).

The search of Horacsek and Alim ("FastSpline: automatic generation of interpolants for lattice
samplings", ACM TOMS 49(2), 2023) for the 8-direction box spline on BCC: one hardware trilinear
fetch covers a 2x2x2 block of one Cartesian grid of texels exactly when the block's weights are
positive and separable (a tensor product), a bilinear fetch a 2x2 block, a linear fetch any two
neighbours of positive weight. With the box spline written as the line integral of the file doc
of Core/bccReconstructionBoxSpline.h (f = integral_0^2 B(S) g(y + (S - 1)(1,1,1)) dS, g
trilinear on the grid of m), this script

1. computes the 32 weights at random points, directly and in the sorted frame P of the shader
   (m = n - 1 + P along the axes by decreasing fraction), and checks they agree;
2. counts the separable 2x2x2 and 2x2 blocks among them in three grids: the sub-lattices (the
   shader's sub-lattice layout), the samples' storage (i, j, k) and the grid of m: none;
3. finds a perfect matching of the 32 sites into sub-lattice neighbours in P (the face
   diagonals of P), the same in every region and parity, and prints the 16 lines of
   bccBoxSplineLinear;
4. checks the quadrature of bccBoxSplineSorted (per cell, the trilinear form at 2 Gauss-Legendre
   nodes per piece plus the exact error term of the quartic, (2h)^5 / 4320 times its fourth
   derivative, h the half width) against the weights, and prints its lines: each site's block
   and texel steps (H0, H1, H2 along (1,1,0), (1,0,1), (0,1,1) of P) and the cell calls;
5. pairs each even site with its partner P + (1,1,1) (the step (1,1,-1) in doubled lattice
   coordinates in every region: the paired layout's texel), finds 22 texels for the 32 sites in
   either parity of the frame's base, checks every site's texel against its lattice site's at
   random bases and axis orders, and prints the lines of bccBoxSplinePaired.

Run: python3 scripts/quintic_fetch_pairs.py (numpy only).
"""
import itertools

import numpy as np

NODES, WEIGHTS = np.polynomial.legendre.leggauss(6)
CELLS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (1, 1, 1), (2, 1, 1), (2, 2, 1), (2, 2, 2)]
SITES = sorted({tuple(c[i] + e[i] for i in range(3)) for c in CELLS
                for e in itertools.product((0, 1), repeat=3)})
INDEX = {p: i for i, p in enumerate(SITES)}
FACE_DIAGONALS = [(1, 1, 0), (1, 0, 1), (0, 1, 1)]


def site_of(m):
    """Doubled lattice coordinates L of grid point m (vtkBCCReconstructionBoxSpline.glsl)."""
    return (m[0] + m[1] - m[2], m[0] - m[1] + m[2], m[0] - m[1] - m[2])


def weights(y):
    """{m: weight} at diagonal coordinates y, the line integral piece by piece (exact)."""
    out = {}
    frac = y - np.floor(y)
    breaks = sorted({0.0, 1.0, 2.0} | {k - f for f in frac for k in range(4) if 0 < k - f < 2})
    for lo, hi in zip(breaks[:-1], breaks[1:]):
        for x, w in zip(NODES, WEIGHTS):
            s = 0.5 * (lo + hi) + 0.5 * (hi - lo) * x
            ws = 0.5 * (hi - lo) * w * (s if s < 1 else 2 - s)
            p = y + s - 1
            base = np.floor(p).astype(int)
            t = p - base
            for e in itertools.product((0, 1), repeat=3):
                m = tuple(base + e)
                out[m] = out.get(m, 0.0) + ws * np.prod([t[i] if e[i] else 1 - t[i] for i in range(3)])
    return {m: v for m, v in out.items() if v > 1e-14}


def sorted_frame_weights(y):
    """The shader's form: {m: weight} from the corners of CELLS in the sorted frame."""
    n = np.floor(y)
    f = y - n
    axes = np.argsort(-f, kind="stable")
    F = f[axes]
    b = [0, 1 - F[0], 1 - F[1], 1 - F[2], 1, 2 - F[0], 2 - F[1], 2 - F[2], 2]
    w = np.zeros(len(SITES))
    for j in range(8):
        cell = np.array(CELLS[j if j < 4 else j - 1])
        half, mid = 0.5 * (b[j + 1] - b[j]), 0.5 * (b[j + 1] + b[j])
        for x, g in zip(NODES, WEIGHTS):
            s = mid + half * x
            t = F + s - cell
            for e in itertools.product((0, 1), repeat=3):
                w[INDEX[tuple(cell + e)]] += half * g * (s if j < 4 else 2 - s) * np.prod(
                    [t[i] if e[i] else 1 - t[i] for i in range(3)])
    out = {}
    for p, i in INDEX.items():
        m = [0, 0, 0]
        for k in range(3):
            m[axes[k]] = int(n[axes[k]]) - 1 + p[k]
        out[tuple(m)] = w[i]
    return out


def separable(block):
    b = np.asarray(block, float)
    if (b <= 0).any():
        return False
    r = b / b.sum()
    marginals = [r.sum(axis=tuple(a for a in range(r.ndim) if a != k)) for k in range(r.ndim)]
    product = marginals[0]
    for m in marginals[1:]:
        product = np.multiply.outer(product, m)
    return np.allclose(r, product, rtol=1e-6, atol=0.0)


def count_blocks(grid, steps):
    """(complete, separable) 2x2x2 and 2x2 blocks of {point: weight} along the three steps."""
    found = {"2x2x2": [0, 0], "2x2": [0, 0]}
    for p in grid:
        corner = np.array(p)
        cube = [[[grid.get(tuple(corner + a * np.array(steps[0]) + b * np.array(steps[1]) +
                                 c * np.array(steps[2])), 0.0) for c in (0, 1)]
                 for b in (0, 1)] for a in (0, 1)]
        if min(np.ravel(cube)) > 0:
            found["2x2x2"][0] += 1
            found["2x2x2"][1] += separable(cube)
        for u, v in itertools.combinations(steps, 2):
            square = [[grid.get(tuple(corner + a * np.array(u) + b * np.array(v)), 0.0)
                       for b in (0, 1)] for a in (0, 1)]
            if min(np.ravel(square)) > 0:
                found["2x2"][0] += 1
                found["2x2"][1] += separable(square)
    return found


def matching(remaining):
    """A perfect matching of the sites into face-diagonal neighbours (backtracking)."""
    if not remaining:
        return []
    p = min(remaining)
    for d in FACE_DIAGONALS:
        q = tuple(p[i] + d[i] for i in range(3))
        if q in remaining:
            rest = matching(remaining - {p, q})
            if rest is not None:
                return [(p, q, d)] + rest
    return None


def glsl_lines(pairs):
    """bccBoxSplineLinear's fetches: weights as sums of cell corners lo[k] (ez = 0), hi[k]."""
    terms = {i: [] for i in range(len(SITES))}
    for k, cell in enumerate(CELLS):
        for e in range(8):
            ex, ey, ez = e & 1, (e >> 1) & 1, e >> 2
            site = INDEX[(cell[0] + ex, cell[1] + ey, cell[2] + ez)]
            terms[site].append("%s%d.%s" % ("l" if ez == 0 else "h", k, "xyzw"[ex + 2 * ey]))
    for a, b, d in pairs:
        offset = "".join(" + %sv%d" % ("" if a[k] == 1 else "%d.0 * " % a[k], k)
                         for k in range(3) if a[k])
        direction = " + ".join("v%d" % k for k in range(3) if d[k])
        yield "  sum += bccPairFetch(volume, %s, %s, at%d%s, %s);" % (
            " + ".join(terms[INDEX[a]]), " + ".join(terms[INDEX[b]]), sum(a) & 1, offset, direction)


PIECES = [(0, "0.0", "1.0 - F.x", True), (1, "1.0 - F.x", "1.0 - F.y", True),
          (2, "1.0 - F.y", "1.0 - F.z", True), (3, "1.0 - F.z", "1.0", True),
          (3, "1.0", "2.0 - F.x", False), (4, "2.0 - F.x", "2.0 - F.y", False),
          (5, "2.0 - F.y", "2.0 - F.z", False), (6, "2.0 - F.z", "2.0", False)]


def sorted_value(F, c):
    """bccBoxSplineSorted's value at sorted fractions F over site coefficients {P: c}."""
    b = [0, 1 - F[0], 1 - F[1], 1 - F[2], 1, 2 - F[0], 2 - F[1], 2 - F[2], 2]
    node = 1.0 / np.sqrt(3.0)
    total = 0.0
    for j, (k, _, _, rising) in enumerate(PIECES):
        cell = np.array(CELLS[k])
        lo, hi = b[j], b[j + 1]
        half, mid = 0.5 * (hi - lo), 0.5 * (hi + lo)
        corner = {e: c[tuple(cell + e)] for e in itertools.product((0, 1), repeat=3)}
        d = sum((-1) ** (3 - sum(e)) * v for e, v in corner.items())  # trilinear coefficient
        value = 0.0
        for s in (mid - node * half, mid + node * half):
            t = F + s - cell
            g = sum(v * np.prod([t[i] if e[i] else 1 - t[i] for i in range(3)])
                    for e, v in corner.items())
            value += (s if rising else 2 - s) * g
        total += half * value + (1 if rising else -1) * 8.0 / 45.0 * half ** 5 * d
    return total


def site_steps(P):
    """(block, steps): site P's texel is Base[block] + steps . (H0, H1, H2)."""
    odd = sum(P) & 1
    Q = (P[0] - odd, P[1], P[2])
    return odd, ((Q[0] + Q[1] - Q[2]) // 2, (Q[0] - Q[1] + Q[2]) // 2, (-Q[0] + Q[1] + Q[2]) // 2)


def glsl_sorted_lines():
    """bccBoxSplineSorted's lines: each cell's new corners fetched just before its pieces."""
    name = lambda p: "c%d%d%d" % p
    fetched = set()
    for k, lo, hi, rising in PIECES:
        C = CELLS[k]
        for p in [(C[0] + ex, C[1] + ey, C[2] + ez) for ex in (0, 1) for ez in (0, 1) for ey in (0, 1)]:
            if p not in fetched:
                fetched.add(p)
                yield "  float %s = bccBoxSplineSite(volume, frame, %d, ivec3(%d, %d, %d));" % (
                    (name(p), site_steps(p)[0]) + site_steps(p)[1])
        corners = lambda ex: "vec4(%s)" % ", ".join(
            name((C[0] + ex, C[1] + ey, C[2] + ez)) for ez in (0, 1) for ey in (0, 1))
        yield "  bccBoxSplineCell(F, vec3(%s), %s, %s, %s,\n    %s, %s, derivatives, sum);" % (
            ", ".join("%.1f" % x for x in C), lo, hi, "true" if rising else "false", corners(0),
            corners(1))


def pair_key(P, odd):
    """The site of P's paired texel (an even L site: lo, its partner P + (1,1,1) hi) when the
    frame's base L0 has parity `odd`: P itself when L(P) is even, else P - (1,1,1)."""
    return P if (sum(P) & 1) == odd else tuple(p - 1 for p in P)


def paired_slots():
    """The texels of the paired layout for each base parity, in first-use order
    (the cells' order of bccBoxSplineSorted), and the sites in that order."""
    order = []
    for k, _, _, _ in PIECES:
        C = CELLS[k]
        for p in [(C[0] + ex, C[1] + ey, C[2] + ez) for ex in (0, 1) for ez in (0, 1) for ey in (0, 1)]:
            if p not in order:
                order.append(p)
    slots = {0: [], 1: []}
    for p in order:
        for odd in (0, 1):
            if pair_key(p, odd) not in slots[odd]:
                slots[odd].append(pair_key(p, odd))
    return order, slots


def check_paired_addressing(rng):
    """Every site's slot texel is its lattice site's texel, (L >> 1) + (0, 0, L.z & 1), in every
    region and base parity (random bases and axis orders)."""
    order, slots = paired_slots()
    unit = {0: (1, 1, 1), 1: (1, -1, -1), 2: (-1, 1, -1)}
    for _ in range(200):
        L0 = tuple(int(v) for v in rng.integers(-20, 20, 3))
        L0 = tuple(v - (v & 1) + (L0[0] & 1) for v in L0)  # one parity on every axis
        perm = rng.permutation(3)
        E = [np.array(unit[a]) for a in perm]
        odd = L0[2] & 1
        site = lambda P: np.array(L0) + sum(P[k] * E[k] for k in range(3))
        texel = lambda L: (L >> 1) + np.array([0, 0, L[2] & 1])
        base = texel(site((0, 0, 0) if odd == 0 else (1, 0, 0)))
        H = [(E[0] + E[1]) >> 1, (E[0] + E[2]) >> 1, (E[1] + E[2]) >> 1]
        for P in order:
            q = pair_key(P, odd)
            block, st = site_steps(q)
            assert block == odd
            t = base + st[0] * H[0] + st[1] * H[1] + st[2] * H[2]
            assert (t == texel(site(P))).all() and ((site(P)[2] & 1) == (0 if q == P else 1))
    return len(slots[0]), len(slots[1])


def glsl_paired_lines():
    """bccBoxSplinePaired's lines: pair fetch j takes slot j of the base parity's list; each
    cell's corners are taken as soon as their fetches are done."""
    order, slots = paired_slots()
    name = lambda p: "c%d%d%d" % p
    fetched, named = 0, set()
    for k, lo, hi, rising in PIECES:
        C = CELLS[k]
        for p in [(C[0] + ex, C[1] + ey, C[2] + ez) for ex in (0, 1) for ez in (0, 1) for ey in (0, 1)]:
            if p in named:
                continue
            a, b = slots[0].index(pair_key(p, 0)), slots[1].index(pair_key(p, 1))
            while fetched <= max(a, b):
                sa, sb = site_steps(slots[0][fetched])[1], site_steps(slots[1][fetched])[1]
                yield "  vec2 u%d = bccBoxSplinePair(volume, frame, ivec3(%d, %d, %d), ivec3(%d, %d, %d));" % (
                    (fetched,) + sa + sb)
                fetched += 1
            even = (sum(p) & 1) == 0
            yield "  float %s = frame.Odd ? u%d.%s : u%d.%s;" % (
                name(p), b, "y" if even else "x", a, "x" if even else "y")
            named.add(p)
        corners = lambda ex: "vec4(%s)" % ", ".join(
            name((C[0] + ex, C[1] + ey, C[2] + ez)) for ez in (0, 1) for ey in (0, 1))
        yield "  bccBoxSplineCell(F, vec3(%s), %s, %s, %s,\n    %s, %s, derivatives, sum);" % (
            ", ".join("%.1f" % x for x in C), lo, hi, "true" if rising else "false", corners(0),
            corners(1))


def main():
    rng = np.random.default_rng(2023)
    points = rng.random((200, 3)) * 6 - 3
    worst = 0.0
    for y in points:
        direct, shader = weights(y), sorted_frame_weights(y)
        assert len(direct) <= 32 and abs(sum(direct.values()) - 1) < 1e-12
        worst = max(worst, max(abs(direct.get(m, 0) - shader.get(m, 0)) for m in set(direct) | set(shader)))
    print("at most 32 positive weights, sum 1; sorted frame against the direct integral: %.1e" % worst)

    layouts = {
        # texel (x, y, z) of one sub-lattice: L = 2 (x, y, z) + s
        "sub-lattice grids": (lambda L: (L[0] >> 1, L[1] >> 1, L[2] >> 1), [(1, 0, 0), (0, 1, 0), (0, 0, 1)]),
        # the samples' storage (i, j, k) = ((X - p) / 2, (Y - p) / 2, Z)
        "samples' storage": (lambda L: ((L[0] - (L[2] & 1)) >> 1, (L[1] - (L[2] & 1)) >> 1, L[2]),
                             [(1, 0, 0), (0, 1, 0), (0, 0, 1)]),
        "grid of m": (None, [(1, 0, 0), (0, 1, 0), (0, 0, 1)]),
    }
    for name, (texel, steps) in layouts.items():
        totals = {"2x2x2": [0, 0], "2x2": [0, 0]}
        for y in points[:40]:
            w = weights(y)
            if texel is None:
                grid = w
            else:  # one grid per sub-lattice for the first layout: key by (texel, parity)
                grid = {}
                for m, v in w.items():
                    L = site_of(m)
                    key = texel(L)
                    grid[key + ((L[2] & 1,) if name == "sub-lattice grids" else ())] = v
                if name == "sub-lattice grids":
                    steps = [(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0)]
            for k, (complete, good) in count_blocks(grid, steps).items():
                totals[k][0] += complete
                totals[k][1] += good
        print("%s: separable blocks 2x2x2 %d of %d, 2x2 %d of %d (40 points)" % (
            name, totals["2x2x2"][1], totals["2x2x2"][0], totals["2x2"][1], totals["2x2"][0]))

    worst = 0.0
    for y in points[:100]:
        f = y - np.floor(y)
        F = np.sort(f)[::-1]
        c = {p: v for p, v in zip(SITES, rng.standard_normal(len(SITES)))}
        w = sorted_frame_weights(y)
        axes = np.argsort(-f, kind="stable")
        n = np.floor(y).astype(int)
        exact = 0.0
        for p in SITES:
            m = [0, 0, 0]
            for k in range(3):
                m[axes[k]] = n[axes[k]] - 1 + p[k]
            exact += w[tuple(m)] * c[p]
        worst = max(worst, abs(sorted_value(F, c) - exact))
    print("2-point Gauss-Legendre plus the quartic's error term against the weights: %.1e" % worst)
    for line in glsl_sorted_lines():
        print(line)

    print("paired texels (even site, partner + (1,1,1)): %d and %d fetches for the "
          "two base parities, addressing checked" % check_paired_addressing(rng))
    for line in glsl_paired_lines():
        print(line)

    pairs = matching(frozenset(SITES))
    print("perfect matching along the face diagonals of P: %d linear fetches" % len(pairs))
    for line in glsl_lines(pairs):
        print(line)


if __name__ == "__main__":
    main()
