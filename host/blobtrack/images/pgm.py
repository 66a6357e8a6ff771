# SPDX-License-Identifier: MIT
"""Image files: binary PGM (P5, 8 bit) and the thesis' one-character-per-pixel text format."""
from __future__ import annotations

from pathlib import Path

import numpy as np


class ImageFormatError(ValueError):
    """An image file that cannot be read; the message names the file and the fault."""


def _tokens(data: bytes, path: str):
    """Yield (token, end offset) of the PGM header, skipping comments."""
    i, n = 0, len(data)
    while True:
        while i < n and data[i:i + 1].isspace():
            i += 1
        if i < n and data[i:i + 1] == b"#":
            while i < n and data[i:i + 1] not in (b"\n", b"\r"):
                i += 1
            continue
        if i >= n:
            raise ImageFormatError(f"{path}: truncated PGM header")
        j = i
        while j < n and not data[j:j + 1].isspace() and data[j:j + 1] != b"#":
            j += 1
        yield data[i:j], j
        i = j


def read_pgm(path: str | Path) -> np.ndarray:
    path = str(path)
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise ImageFormatError(f"{path}: cannot read ({exc.strerror})") from None
    if not data.startswith(b"P5"):
        raise ImageFormatError(f"{path}: not a binary PGM (P5) file")
    tok = _tokens(data, path)
    next(tok)
    fields = []
    end = 0
    for _ in range(3):
        t, end = next(tok)
        if not t.isdigit():
            raise ImageFormatError(f"{path}: malformed PGM header field {t[:20]!r}")
        fields.append(int(t))
    width, height, maxval = fields
    if width <= 0 or height <= 0:
        raise ImageFormatError(f"{path}: image size {width}x{height} is empty")
    if not 0 < maxval <= 255:
        raise ImageFormatError(f"{path}: maxval {maxval} is not an 8-bit PGM (1..255)")
    pixels = data[end + 1:]
    need = width * height
    if len(pixels) < need:
        raise ImageFormatError(f"{path}: truncated pixel data ({len(pixels)} of {need} bytes)")
    return np.frombuffer(pixels[:need], dtype=np.uint8).reshape(height, width).copy()


def write_pgm(path: str | Path, image: np.ndarray) -> None:
    image = np.asarray(image)
    if image.ndim != 2 or image.dtype != np.uint8:
        raise ValueError("write_pgm needs a 2-D uint8 array")
    h, w = image.shape
    Path(path).write_bytes(b"P5\n%d %d\n255\n" % (w, h) + image.tobytes())


def read_text(path: str | Path) -> np.ndarray:
    """Thesis text format: one line per row, '0' background, '1'..'9' foreground intensity."""
    path = str(path)
    try:
        lines = [ln.rstrip("\r\n") for ln in Path(path).read_text().splitlines()]
    except (OSError, UnicodeDecodeError) as exc:
        raise ImageFormatError(f"{path}: cannot read text image ({exc})") from None
    lines = [ln for ln in lines if ln.strip() and not ln.startswith("#")]
    if not lines:
        raise ImageFormatError(f"{path}: text image has no rows")
    width = len(lines[0])
    for y, ln in enumerate(lines):
        if len(ln) != width:
            raise ImageFormatError(f"{path}: row {y} has {len(ln)} pixels, row 0 has {width}")
        bad = [c for c in ln if c not in "0123456789"]
        if bad:
            raise ImageFormatError(f"{path}: row {y} has character {bad[0]!r} (only 0..9 allowed)")
    return np.array([[int(c) for c in ln] for ln in lines], dtype=np.uint8)


def write_text(path: str | Path, image: np.ndarray) -> None:
    image = np.asarray(image)
    if image.max(initial=0) > 9:
        raise ValueError("text format holds intensities 0..9 only")
    Path(path).write_text("\n".join("".join(str(int(v)) for v in row) for row in image) + "\n")


def read_image(path: str | Path) -> np.ndarray:
    """Read a PGM, or a thesis text image when the file name ends in .txt."""
    if str(path).endswith(".txt"):
        return read_text(path)
    return read_pgm(path)
