#!/usr/bin/env python3
"""The surface corpus of the certified topology's tests: a seeded, reproducible set of small
polynomial surfaces of every kind of the parser (docs/topology.md, "The corpus").

  make_corpus.py OUT_DIR [--seed S]

writes OUT_DIR/NAME.surf for: cubic and quartic height functions and parametric surfaces with
small random integer or decimal coefficients on [-1, 1]^2 and [0, 1]^2, bicubic Bezier patches
with random control points, and the hand-made surfaces of the issue (fixed). The same seed
gives the same files.
"""
import argparse
import os
import random


def coefficient(rng, scale):
    """A small integer or a one- or two-digit decimal, nonzero."""
    while True:
        if rng.random() < 0.5:
            c = rng.randint(-3, 3) * scale
            text = str(c) if isinstance(c, int) else f"{c:g}"
        else:
            c = rng.randint(-9, 9) / 10 * scale
            text = f"{c:.2f}".rstrip("0").rstrip(".")
        if float(text) != 0:
            return text


def monomial(i, j):
    parts = []
    if i:
        parts.append("u" if i == 1 else f"u^{i}")
    if j:
        parts.append("v" if j == 1 else f"v^{j}")
    return "*".join(parts)


def poly(rng, degrees, terms, scale=1):
    """A sum of `terms` random monomials u^i v^j with i + j in `degrees`."""
    monos = [(i, d - i) for d in degrees for i in range(d + 1)]
    chosen = rng.sample(monos, min(terms, len(monos)))
    out = []
    for i, j in sorted(chosen, key=lambda m: (-(m[0] + m[1]), -m[0])):
        c = coefficient(rng, scale)
        out.append(f"({c})*{monomial(i, j)}")
    return " + ".join(out)


def domain(rng):
    return "domain -1 1 -1 1" if rng.random() < 0.5 else "domain 0 1 0 1"


def height(rng, top):
    # A nondegenerate quadratic part (so that the surface is curved), then random higher terms.
    quad = f"0.5*u^2 + ({coefficient(rng, 1)})*u*v + ({rng.choice(['0.3', '0.7', '1', '1.5', '2'])})*v^2"
    return quad + " + " + poly(rng, range(3, top + 1), 2 + top)


def parametric(rng):
    x = "u + " + poly(rng, [2], 1, 0.1)
    y = "v + " + poly(rng, [2], 1, 0.1)
    z = poly(rng, [2], 2) + " + " + poly(rng, [3], 2, 0.1)
    return f"x {x}\ny {y}\nz {z}"


def bezier(rng):
    rows = []
    for j in range(4):
        for i in range(4):
            x = i / 3 + rng.randint(-5, 5) / 100
            y = j / 3 + rng.randint(-5, 5) / 100
            z = rng.randint(-10, 10) / 10
            rows.append(f"{x:g} {y:g} {z:g}")
    return "bezier 3 3\n" + "\n".join(rows)


FIXED = {
    # The surfaces: special fibres of S_p (minutes, gigabytes before the limits), no
    # projection generic in u, the monkey saddle, a mirror-symmetric cubic.
    "issue-special-fibres": "domain -1 1 -1 1\nx u + 0.1*v^2\ny v + u^2/4\nz u*v + 0.2*u^3 + 0.1*v^3",
    "issue-not-generic-in-u": "domain -1 1 -1 1\nx u\ny v + 0.1*u^2\nz 0.5*u^2 + 0.3*v^2 + 0.2*u*v^2",
    "monkey-saddle": "domain -1 1 -1 1\nheight u^3 - 3*u*v^2",
    "mirror-cubic": "domain -1 1 -1 1\nheight 0.5*u^2 + 0.5*v^2 + u^3",
}


def corpus(seed):
    rng = random.Random(seed)
    out = {}
    for k in range(10):
        out[f"cubic-height-{k}"] = f"{domain(rng)}\nheight {height(rng, 3)}"
    for k in range(6):
        out[f"quartic-height-{k}"] = f"{domain(rng)}\nheight {height(rng, 4)}"
    for k in range(8):
        out[f"parametric-{k}"] = f"{domain(rng)}\n{parametric(rng)}"
    for k in range(4):
        out[f"bezier33-{k}"] = f"domain 0 1 0 1\n{bezier(rng)}"
    out.update(FIXED)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    ap.add_argument("--seed", type=int, default=17)
    a = ap.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    for name, text in corpus(a.seed).items():
        with open(os.path.join(a.out_dir, name + ".surf"), "w") as f:
            f.write(f"# jetridge test corpus (make_corpus.py --seed {a.seed}): {name}\n{text}\n")


if __name__ == "__main__":
    main()
