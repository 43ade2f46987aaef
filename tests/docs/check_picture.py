#!/usr/bin/python3
"""Checks a picture tools/plot wrote: it exists, has the asked size, and is
not blank.

  check_picture.py FILE WIDTH HEIGHT [--min-colours N] [--min-frames N]

--min-colours: at least N distinct colours (a blank or one-colour picture
has 1 or 2; a coloured particle plot has hundreds). --min-frames: an
animated GIF with at least N frames."""
import argparse
import sys

import numpy as np
from PIL import Image


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file")
    ap.add_argument("width", type=int)
    ap.add_argument("height", type=int)
    ap.add_argument("--min-colours", type=int, default=16)
    ap.add_argument("--min-frames", type=int, default=1)
    a = ap.parse_args()
    try:
        im = Image.open(a.file)
    except OSError as e:
        print(f"FAIL {a.file}: {e}")
        return 1
    ok = True
    if im.size != (a.width, a.height):
        print(f"FAIL {a.file}: size {im.size[0]}x{im.size[1]}, asked {a.width}x{a.height}")
        ok = False
    frames = getattr(im, "n_frames", 1)
    if frames < a.min_frames:
        print(f"FAIL {a.file}: {frames} frame(s), expected at least {a.min_frames}")
        ok = False
    im.seek(frames - 1)
    rgb = np.asarray(im.convert("RGB"), dtype=np.uint32).reshape(-1, 3)
    _, counts = np.unique((rgb[:, 0] << 16) | (rgb[:, 1] << 8) | rgb[:, 2], return_counts=True)
    n = len(counts)
    # the most common colour is the background: the rest must cover some of the picture
    drawn = 1.0 - counts.max() / len(rgb)
    if n < a.min_colours:
        print(f"FAIL {a.file}: {n} distinct colours, expected at least {a.min_colours}")
        ok = False
    if drawn < 0.02:
        print(f"FAIL {a.file}: only {drawn:.1%} of the picture differs from its background")
        ok = False
    print(f"{'PASS' if ok else 'FAIL'} {a.file}: {im.size[0]}x{im.size[1]}, {frames} frame(s), "
          f"{n} colours, {drawn:.0%} drawn")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
