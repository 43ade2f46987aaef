#!/usr/bin/python3
"""Checks a picture tools/plot wrote: it exists, has the asked size, and is
not blank.

  check_picture.py FILE WIDTH HEIGHT [--min-colours N] [--min-frames N] [--panels N]

--min-colours: at least N distinct colours (a blank or one-colour picture
has 1 or 2; a coloured particle plot has hundreds). --min-frames: an
animated GIF with at least N frames. --panels: the picture holds N framed
panels (found by their black frames) that fill it: together they span at
least 70 % of its width or of its height, the room left over is shared
about evenly on either side (not all of it on one side), and no gap
between panels is wider than a tenth of the picture."""
import argparse
import sys

import numpy as np
from PIL import Image


def dark_lines(dark, min_length):
    """Horizontal runs of dark pixels at least min_length long, as
    {(x0, x1): [row, ...]}, runs a pixel or two apart taken as one."""
    lines = {}
    for y, row in enumerate(dark):
        edges = np.diff(np.concatenate(([0], row.astype(np.int8), [0])))
        for a, b in zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]):
            if b - a < min_length:
                continue
            key = next((k for k in lines if abs(k[0] - a) <= 2 and abs(k[1] - b) <= 2), (int(a), int(b)))
            lines.setdefault(key, []).append(y)
    return lines


def panel_boxes(rgb):
    """The panels' frames (x0, y0, x1, y1): a frame's top and bottom edges
    are dark lines of the same extent (a colour bar's are too short)."""
    dark = rgb.max(axis=2) < 60
    boxes = []
    for (x0, x1), rows in dark_lines(dark, max(20, dark.shape[1] // 20)).items():
        edges = []  # neighbouring rows of one edge as one
        for y in rows:
            if edges and y - edges[-1][-1] <= 2:
                edges[-1].append(y)
            else:
                edges.append([y])
        for top, bottom in zip(edges[0::2], edges[1::2]):
            boxes.append((x0, top[0], x1, bottom[-1]))
    return boxes


def spread(intervals, size):
    """The covered extent of intervals on [0, size): (first, last, widest gap)."""
    intervals = sorted(intervals)
    gap, end = 0, intervals[0][1]
    for a, b in intervals[1:]:
        gap = max(gap, a - end)
        end = max(end, b)
    return intervals[0][0], end, gap


def check_panels(rgb, n):
    """"" if n panels fill the picture, else what is wrong."""
    h, w = rgb.shape[:2]
    boxes = panel_boxes(rgb)
    if len(boxes) != n:
        return f"{len(boxes)} framed panels found, expected {n}"
    x0, x1, gx = spread([(b[0], b[2]) for b in boxes], w)
    y0, y1, gy = spread([(b[1], b[3]) for b in boxes], h)
    problems = []
    if max((x1 - x0) / w, (y1 - y0) / h) < 0.7:
        problems.append(f"the panels span {(x1 - x0) / w:.0%} of the width and {(y1 - y0) / h:.0%} of the height")
    if abs(x0 - (w - x1)) > 0.2 * w:
        problems.append(f"the room left and right of the panels is uneven ({x0} and {w - x1} pixels)")
    if abs(y0 - (h - y1)) > 0.2 * h:
        problems.append(f"the room above and below the panels is uneven ({y0} and {h - y1} pixels)")
    if gx > 0.1 * w or gy > 0.1 * h:
        problems.append(f"a gap of {max(gx / w, gy / h):.0%} between panels")
    return "; ".join(problems)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file")
    ap.add_argument("width", type=int)
    ap.add_argument("height", type=int)
    ap.add_argument("--min-colours", type=int, default=16)
    ap.add_argument("--min-frames", type=int, default=1)
    ap.add_argument("--panels", type=int, help="N panels that fill the picture")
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
    if a.panels:
        problem = check_panels(np.asarray(im.convert("RGB")), a.panels)
        if problem:
            print(f"FAIL {a.file}: {problem}")
            ok = False
    print(f"{'PASS' if ok else 'FAIL'} {a.file}: {im.size[0]}x{im.size[1]}, {frames} frame(s), "
          f"{n} colours, {drawn:.0%} drawn")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
