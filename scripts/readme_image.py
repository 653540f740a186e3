#!/usr/bin/env python3
"""Makes docs/images/hero.png, the README's picture, from a `make demo` report:

    readme_image.py out/report docs/images/hero.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    report, out = sys.argv[1], sys.argv[2]
    base = f"{report}/images/default_front_point_"
    panels = [(base + "volumes.png", "volumes (exact): point light"),
              (base + "cubemap.png", "cubemap 1024, PCF 3x3"),
              (base + "cubemap_error.png", "cubemap vs ray-traced reference")]
    fig, axes = plt.subplots(1, 3, figsize=(15, 3.3))
    for ax, (file, title) in zip(axes, panels):
        ax.imshow(mpimg.imread(file))
        ax.set_title(title, fontsize=10)
        ax.axis("off")
    fig.text(0.5, 0.01, "error map: grey agrees, red = missed shadow, blue = false shadow, amber = raster and ray "
             "see different surfaces, green = light behind the surface", ha="center", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    return 0


if __name__ == "__main__":
    sys.exit(main())
