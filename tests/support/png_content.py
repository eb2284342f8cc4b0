#!/usr/bin/python3
"""Prints what a PNG shows, for the C++ tests of the commands that draw: its width and height in
pixels and the fraction of its pixels that differ from the background (the top-left pixel's
colour). A blank figure has none; the figures seaforce draws have 5 % and more.

    png_content.py FILE    ->  "WIDTH HEIGHT INK"
"""

import sys

import matplotlib.image
import numpy as np


def main(path):
    image = matplotlib.image.imread(path)
    height, width = image.shape[:2]
    rgb = image[..., :3]
    ink = float(np.any(np.abs(rgb - rgb[0, 0]) > 0.05, axis=-1).mean())
    print(f"{width} {height} {ink:.6f}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
