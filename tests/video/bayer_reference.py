# SPDX-License-Identifier: MIT
"""numpy reference of bt_bayer_grey (RGGB): the 2x2 window ending at each pixel, thesis eq. 4.2."""
import numpy as np


def bayer_grey(raw: np.ndarray, red_x: int = 0, red_y: int = 0) -> np.ndarray:
    h, w = raw.shape
    raw = raw.astype(np.int64)
    ys, xs = np.mgrid[0:h, 0:w]
    red = (xs % 2 == red_x) & (ys % 2 == red_y)
    blue = (xs % 2 != red_x) & (ys % 2 != red_y)
    out = np.zeros((h, w), np.int64)
    for y in range(1, h):
        for x in range(1, w):
            win = [(y - 1, x - 1), (y - 1, x), (y, x - 1), (y, x)]
            r = sum(raw[p] for p in win if red[p])
            b = sum(raw[p] for p in win if blue[p])
            g = sum(raw[p] for p in win if not red[p] and not blue[p])
            out[y, x] = (77 * r + 75 * g + 29 * b) >> 8
    return out.astype(np.uint8)
