"""Stippling a photo from Python, notebook style: sample, draw, measure.

    python3 samples/python_example.py [OUTPUT_FOLDER]

Writes camera.svg (the drawing), camera-points.png (the points, coloured by
their level in the tiling) and camera-metrics.png (rho against the number of
points, and the radial spectrum) into OUTPUT_FOLDER, a new temporary folder
by default. Needs the module built (docs/python.md) and matplotlib.
"""
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no window
import matplotlib.pyplot as plt
import numpy as np
import stipple

out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="stipple-example-"))
photo = Path(__file__).resolve().parent / "camera.png"

# %% The importance map the command line would sample (darkness in linear light), and its points.
importance = stipple.importance(str(photo))
points = stipple.sample(importance, n=20000)
print(f"{len(points)} points on {importance.shape[1]} x {importance.shape[0]}, "
      f"levels {points['level'].min()}..{points['level'].max()}, "
      f"radius {points['radius'].min():.2f}..{points['radius'].max():.2f} px")

# %% Drawn as `stipple camera.png -o camera.svg` draws it.
stipple.draw(points, importance, path=str(out / "camera.svg"))

# %% The points themselves, coloured by level.
fig, ax = plt.subplots(figsize=(6, 6))
ax.scatter(points["x"], points["y"], s=0.3, c=points["level"], cmap="viridis")
ax.set_xlim(0, importance.shape[1])
ax.set_ylim(importance.shape[0], 0)  # rows go down
ax.set_aspect("equal")
ax.set_title("stipple.sample: 20000 points by level")
fig.savefig(out / "camera-points.png", dpi=100)

# %% Blue-noise quality: rho against the local density, and the spectrum of a constant map.
counts = [2000, 5000, 10000, 20000]
rhos = [stipple.metrics.rho(stipple.sample(importance, n=n), importance=importance) for n in counts]
for n, r in zip(counts, rhos):
    print(f"n={n}: rho_min {r['rho_min']:.3f}, rho_avg {r['rho_avg']:.3f}")
grey = np.full((512, 512), 0.5, np.float32)
spectrum = stipple.metrics.spectrum(stipple.sample(grey, n=20000), window=(0, 0, 512, 512))

fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
left.plot(counts, [r["rho_min"] for r in rhos], "o-", label="rho_min")
left.plot(counts, [r["rho_avg"] for r in rhos], "s-", label="rho_avg")
left.set_xlabel("points")
left.set_ylabel("nearest-neighbour distance / hexagonal")
left.legend()
right.plot(spectrum["frequency"], spectrum["power"])
right.axhline(1, color="grey", lw=0.5)
right.set_xlabel("frequency (units of sqrt(N)/2)")
right.set_ylabel("power")
right.set_title("radial spectrum, constant grey")
fig.tight_layout()
fig.savefig(out / "camera-metrics.png", dpi=100)
print(f"wrote {out}")
