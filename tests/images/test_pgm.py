# SPDX-License-Identifier: MIT
import numpy as np
import pytest
from blobtrack.images import (
    ImageFormatError,
    generate,
    read_image,
    read_pgm,
    read_text,
    write_pgm,
    write_text,
)


def test_pgm_round_trip(tmp_path):
    img = np.random.default_rng(1).integers(0, 256, (7, 11), dtype=np.uint8)
    write_pgm(tmp_path / "a.pgm", img)
    assert np.array_equal(read_pgm(tmp_path / "a.pgm"), img)


def test_pgm_with_comments(tmp_path):
    (tmp_path / "c.pgm").write_bytes(b"P5\n# made by hand\n3 1\n# max\n255\n\x01\x02\x03")
    assert read_pgm(tmp_path / "c.pgm").tolist() == [[1, 2, 3]]


@pytest.mark.parametrize("data,msg", [
    (b"P2\n1 1\n255\n0", "not a binary PGM"),
    (b"P5\n2 2\n255\n\x00\x00", "truncated pixel data"),
    (b"P5\n2", "truncated PGM header"),
    (b"P5\n2 x\n255\n", "malformed"),
    (b"P5\n2 2\n65535\n", "maxval"),
    (b"P5\n0 2\n255\n", "empty"),
])
def test_bad_pgm_gives_clear_error(tmp_path, data, msg):
    p = tmp_path / "bad.pgm"
    p.write_bytes(data)
    with pytest.raises(ImageFormatError, match=msg):
        read_pgm(p)


def test_missing_file(tmp_path):
    with pytest.raises(ImageFormatError, match="cannot read"):
        read_image(tmp_path / "none.pgm")


def test_text_format(tmp_path):
    (tmp_path / "t.txt").write_text("0120\n9000\n")
    img = read_text(tmp_path / "t.txt")
    assert img.tolist() == [[0, 1, 2, 0], [9, 0, 0, 0]]
    write_text(tmp_path / "u.txt", img)
    assert np.array_equal(read_image(tmp_path / "u.txt"), img)


@pytest.mark.parametrize("text,msg", [("01\n0\n", "row 1 has 1"), ("0a\n", "character"), ("\n", "no rows")])
def test_bad_text_image(tmp_path, text, msg):
    (tmp_path / "t.txt").write_text(text)
    with pytest.raises(ImageFormatError, match=msg):
        read_text(tmp_path / "t.txt")


def test_generators_are_seeded():
    a = generate("noise", 5, 30, 20)[0]
    b = generate("noise", 5, 30, 20)[0]
    c = generate("noise", 6, 30, 20)[0]
    assert np.array_equal(a.image, b.image) and not np.array_equal(a.image, c.image)
    assert a.image.shape == (20, 30)
    objs = generate("objects", 3)[0]
    assert objs.image.shape == (1024, 1023) and objs.image.max() >= 16
