"""TR-689's Figure 1 from Python: the fidelity of the six polygonizations of the
Figure-1 shape, and the curvature of its cup along a ray from the EV.

    python crates/limitsurf-py/examples/figure_one.py [curvature.png]

Prints the fidelity table (the one `limitsurf compare` prints) under the
eigenvector-designed 2-ring scheme at λ = 0.9, TR-689's worked example. With a PNG
path and matplotlib installed, also plots the Gaussian curvature K of the exact limit
surface along the diagonal of a face at the EV, under Catmull-Clark and the two
λ = 0.9 families.
"""

import sys

import numpy as np

import limitsurf

SCHEME = "bounded-2ring:lambda=0.9"
COLUMNS = [
    ("method", "method", "{}"),
    ("triangles", "triangles", "{}"),
    ("max dev °", "max_normal_deviation_deg", "{:.2f}"),
    ("rms dev °", "rms_normal_deviation_deg", "{:.3f}"),
    ("max dev near EVs °", "max_normal_deviation_near_deg", "{:.2f}"),
    ("max distance", "max_distance", "{:.2e}"),
]


def fidelity_table(cage: limitsurf.Mesh) -> str:
    report = limitsurf.compare(cage, levels=3, scheme=SCHEME)
    lines = [
        "| " + " | ".join(title for title, _, _ in COLUMNS) + " |",
        "|" + "---|" * len(COLUMNS),
    ]
    for row in report["methods"]:
        cells = [fmt.format(row[key]) for _, key, fmt in COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    for r in report["refused"]:
        lines.append(f"{r['method']} refused: {r['error']}")
    return "\n".join(lines)


def curvature_along_the_diagonal(cage: limitsurf.Mesh, scheme: str):
    """K at (t, t) of the first face, from t = 2^-20 to 1/2 (the EV is corner 0)."""
    t = np.logspace(-20, -1, 200, base=2.0)
    ev = limitsurf.Evaluator(cage, scheme)
    out = ev.evaluate(np.zeros(len(t), dtype=np.int64), t, t, derivatives=2)
    distance = np.linalg.norm(out["position"] - ev.evaluate(0, 0.0, 0.0)["position"], axis=1)
    return distance, out["gaussian_curvature"]


def main(argv) -> None:
    cage = limitsurf.shape("figure-1")
    print(f"figure-1 ({cage.vertex_count} vertices, {cage.face_count} faces) under {SCHEME}, level 3")
    print(fidelity_table(cage))
    if len(argv) < 2:
        return
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot (pip install matplotlib)")
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    for scheme in ("catmull-clark", "bounded:lambda=0.9", SCHEME):
        d, k = curvature_along_the_diagonal(cage, scheme)
        ax.semilogx(d, k, label=scheme)
    # K spans four decades near a Catmull-Clark EV: linear within ±1, logarithmic beyond.
    ax.set_yscale("symlog", linthresh=1.0)
    ax.set_xlabel("distance from the EV")
    ax.set_ylabel("Gaussian curvature K")
    ax.set_title("figure-1: K along a diagonal from the valence-8 EV (exact limit surface)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(argv[1], dpi=100)
    print(f"wrote {argv[1]}")


if __name__ == "__main__":
    main(sys.argv)
