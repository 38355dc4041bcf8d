"""Work-precision plot of the error-controlled time stepping (README Performance section).

Reads target/startup_work_precision.csv (written by `cargo bench --bench startup`, part
"scan": the 72 x 12 start-up at the default tolerances scaled by 4, 1 and 1/4 with ROS34PW2 (the
default) and ROS2, and the fixed-step scheme, errors against tests/data/reference_startup_72x12.csv) and writes
docs/work_precision.png: CPU time against the largest contact-force error (per cent of the load)
and the peak-temperature error.

Usage: python benches/plot_work_precision.py [CSV] [PNG]   (matplotlib, numpy: requirements.txt)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

src = sys.argv[1] if len(sys.argv) > 1 else "target/startup_work_precision.csv"
dst = sys.argv[2] if len(sys.argv) > 2 else "docs/work_precision.png"
rows = list(csv.DictReader(open(src)))
fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for ax, key, label in [
    (axes[0], "max_contact_force_error_n", "largest contact-force error [% of load]"),
    (axes[1], "peak_temperature_error_k", "peak-temperature error [K]"),
]:
    for scheme, marker in [("ROS34PW2", "o-"), ("ROS2", "^-"), ("fixed", "s")]:
        pts = [r for r in rows if r["scheme"].startswith(scheme)]
        if not pts:
            continue
        x = [abs(float(r[key])) * (0.1 if key.startswith("max_contact") else 1.0) for r in pts]
        y = [float(r["cpu_s"]) for r in pts]
        ax.loglog(x, y, marker, label=pts[0]["scheme"])
        for r, xi, yi in zip(pts, x, y):
            if r["tolerance_factor"] not in ("", "NaN", "nan"):
                ax.annotate(f"x{float(r['tolerance_factor']):g}", (xi, yi), textcoords="offset points", xytext=(4, 4))
    ax.set_xlabel(label)
    # Ticks at 1, 2, 5 per decade, labelled plainly: the default minor labels of a log axis
    # spanning about one decade overlap.
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(matplotlib.ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_ylabel("CPU time [s]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
fig.suptitle("Table 5 start-up, full model, 72 x 12, 0.1 s: work against error (reference: fine fixed step)")
fig.tight_layout()
fig.savefig(dst, dpi=120)
print(dst)
