# SPDX-License-Identifier: MIT
"""Second, independent implementation for the cross-check: OpenCV labelling, features by np.bincount."""
import cv2
import numpy as np
from blobtrack.model import RAW_FEATURES


def opencv_regions(image: np.ndarray, threshold: int, weight: str = "value") -> list[dict]:
    f = image >= threshold
    c = f.copy()
    # the closing written independently: a background pixel between two foreground pixels of its row
    left = np.zeros_like(f)
    right = np.zeros_like(f)
    left[:, 1:] = f[:, :-1]
    right[:, :-1] = f[:, 1:]
    c |= left & right
    n, labels, stats, _ = cv2.connectedComponentsWithStats(c.astype(np.uint8), connectivity=8, ltype=cv2.CV_32S)
    ys, xs = np.nonzero(f)
    lab = labels[ys, xs]
    w = image[ys, xs].astype(np.int64) - (threshold if weight == "offset" else 0)
    xs = xs.astype(np.int64)
    ys = ys.astype(np.int64)

    def s(v):
        # exact integer bincount: split into 2^24 digits so float64 accumulation stays exact
        v = np.asarray(v, dtype=np.int64)
        neg = v < 0
        a = np.abs(v)
        lo, hi = a & 0xFFFFFF, a >> 24
        sign = np.where(neg, -1, 1)
        r_lo = np.rint(np.bincount(lab, weights=sign * lo, minlength=n)).astype(np.int64)
        r_hi = np.rint(np.bincount(lab, weights=sign * hi, minlength=n)).astype(np.int64)
        return r_lo + (r_hi << 24)

    def ext(v, fn):
        out = np.full(n, np.iinfo(np.int64).max if fn is np.minimum else np.iinfo(np.int64).min, dtype=np.int64)
        fn.at(out, lab, np.asarray(v, dtype=np.int64))
        return out

    cols = {
        "count": np.bincount(lab, minlength=n),
        "min_x": ext(xs, np.minimum), "max_x": ext(xs, np.maximum),
        "min_y": ext(ys, np.minimum), "max_y": ext(ys, np.maximum),
        "sum_x": s(xs), "sum_y": s(ys), "sum_xx": s(xs * xs), "sum_yy": s(ys * ys), "sum_xy": s(xs * ys),
        "sum_w": s(w), "sum_wx": s(w * xs), "sum_wy": s(w * ys),
        "min_xpy": ext(xs + ys, np.minimum), "max_xpy": ext(xs + ys, np.maximum),
        "min_xmy": ext(xs - ys, np.minimum), "max_xmy": ext(xs - ys, np.maximum),
    }
    out = []
    for i in range(1, n):
        region = {k: int(cols[k][i]) for k in RAW_FEATURES}
        # the bounding box over F equals OpenCV's box over C (closed pixels lie between F pixels of one row)
        assert (region["min_x"], region["min_y"]) == (stats[i, cv2.CC_STAT_LEFT], stats[i, cv2.CC_STAT_TOP])
        assert region["max_x"] == stats[i, cv2.CC_STAT_LEFT] + stats[i, cv2.CC_STAT_WIDTH] - 1
        assert region["max_y"] == stats[i, cv2.CC_STAT_TOP] + stats[i, cv2.CC_STAT_HEIGHT] - 1
        assert region["count"] <= stats[i, cv2.CC_STAT_AREA]
        out.append(region)
    return out
