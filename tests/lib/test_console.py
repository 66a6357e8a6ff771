# SPDX-License-Identifier: MIT
"""The C console (bt_console) of docs/protocol.md: every command, every parameter set and read back,
and over 10,000 generated malformed lines answered with an error and no change of state."""
import re

import pytest
from blobtrack.board import clib
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

END = re.compile(r"^(OK|ERR [1-7] [ -~]+)$")
PROTOCOL = (clib.ROOT / "docs/protocol.md").read_text()

VALID = {  # parameter: (values to set, what `get` prints back)
    "threshold": (["0"], "threshold 0"), "weight": (["offset"], "weight offset"),
    "min_count": (["5"], "min_count 5"), "max_count": (["4000"], "max_count 4000"),
    "roi": (["1", "2", "300", "400"], "roi 1 2 300 400"), "line_width": (["752"], "line_width 752"),
    "distortion_c": (["375.5", "239.25"], "distortion_c 375.5 239.25"),
    "distortion_k": (["-2.5e-7"], "distortion_k -2.5e-07"), "pixel_pitch": (["2.2"], "pixel_pitch 2.2"),
    "can_bitrate": (["500000"], "can_bitrate 500000"), "can_base": (["512"], "can_base 512"),
    "robots": (["16"], "robots 16"), "led_spacing": (["10", "30.5"], "led_spacing 10 30.5"),
    "lost_limit": (["7"], "lost_limit 7"), "roi_half": (["60"], "roi_half 60"),
    "exposure": (["4000"], "exposure 4000"), "gain": (["2.5"], "gain 2.5"),
}
INVALID = {  # one out-of-range value set per parameter
    "threshold": ["256"], "weight": ["2"], "min_count": ["0"], "max_count": ["0"], "roi": ["5", "0", "4", "0"],
    "line_width": ["65536"], "distortion_c": ["1e6", "0"], "distortion_k": ["0.01"], "pixel_pitch": ["0"],
    "can_bitrate": ["123"], "can_base": ["288"], "robots": ["17"], "led_spacing": ["30", "10"],
    "lost_limit": ["0"], "roi_half": ["3"], "exposure": ["0"], "gain": ["0.5"],
}


def test_every_parameter_is_documented_settable_and_read_back():
    assert set(VALID) == set(clib.param_names()) == set(INVALID)
    c = clib.Console()
    for name, (values, shown) in VALID.items():
        assert f"`{name}`" in PROTOCOL, f"{name} missing in docs/protocol.md"
        assert c.line(f"set {name} {' '.join(values)}") == [shown, "OK"]
        assert c.line(f"get {name}") == [shown, "OK"]
    everything = c.line("get all")
    assert everything[-1] == "OK" and [ln for _, ln in VALID.values()] == everything[:-1]
    for name, values in INVALID.items():
        before = c.params()
        assert c.line(f"set {name} {' '.join(values)}")[-1].startswith("ERR 2 "), name
        assert c.params() == before, name


def test_the_other_commands():
    c = clib.Console("9.9")
    help_ = c.line("help")
    assert help_[-1] == "OK" and all(cmd in "\n".join(help_) for cmd in ("get", "set", "reinit", "status", "stream"))
    assert c.line("version") == ["blobtrack 9.9", "OK"]
    assert c.line("reinit") == ["OK"] and c.c.reinit_request == 1
    st_ = c.line("status")
    assert st_[-1] == "OK" and "frames 0" in st_ and any(s.startswith("can_bus_off ") for s in st_)
    assert c.line("stream poses on") == ["OK"] and c.cfg.stream_poses == 1
    pose = clib.ffi_lib()[0].new("bt_pose *", {"robot": 2, "counter": 7, "status": 4})
    c._out.clear()
    c.lib.bt_console_pose(c.c, pose, 1500.25, -3.5, 359.9)
    assert b"".join(c._out) == b"P 2 1500.25 -3.50 359.9 7 4\n"
    assert c.line("stream off") == ["OK"] and c.cfg.stream_poses == 0
    assert c.line("") == ["OK"] and c.line("   \t ") == ["OK"]


@pytest.mark.parametrize("line,code", [
    ("frobnicate", 1), ("set threshold 300", 2), ("set threshold", 3), ("get threshold extra", 3),
    ("set nosuch 1", 4), ("get nosuch", 4), ("x" * 121, 5), ("set threshold \x01", 6), ("set threshold 1e", 7),
    ("set threshold nan", 7), ("set threshold inf", 7), ("set threshold 0x10", 7), ("set roi 1 2 3", 3),
    ("set roi 1 2 3 4 5", 3), ("stream poses maybe", 3), ("stream sideways on", 4), ("help me", 3),
    ("set weight heavy", 7), ("a b c d e f g h i j", 3), ("set threshold 12.5", 2),
])
def test_malformed_lines_get_their_error(line, code):
    c = clib.Console()
    before = c.params()
    out = c.line(line)
    assert out[-1].startswith(f"ERR {code} "), out
    assert len(out) == 1 and c.params() == before


def test_bytes_in_any_split_and_crlf():
    c = clib.Console()
    text = b"set threshold 77\r\nget thres"
    out = "".join(c.feed(text[i:i + 1]) for i in range(len(text)))
    out += c.feed(b"hold\r\n")
    assert out.splitlines() == ["threshold 77", "OK", "threshold 77", "OK"]
    # an overlong line is answered once, at its end, and the next line is fine again
    assert c.feed(b"y" * 500 + b"\n").splitlines() == ["ERR 5 line too long"]
    assert c.line("get robots") == ["robots 3", "OK"]


WORDS = ["set", "get", "help", "status", "reinit", "stream", "version", "all", "on", "off", "poses", *clib.param_names()]
garbage = st.one_of(
    st.binary(max_size=160).map(lambda b: b.replace(b"\n", b"")),
    st.lists(st.sampled_from(WORDS) | st.from_regex(r"[-+]?[0-9.eE]{0,8}", fullmatch=True)
             | st.text(st.characters(min_codepoint=0, max_codepoint=255), max_size=6), max_size=9)
    .map(lambda ws: " ".join(ws).encode("latin-1").replace(b"\n", b"")),
)


@settings(max_examples=10_500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(line=garbage)
def test_generated_lines_end_in_ok_or_err_and_errors_change_nothing(line):
    c = _CONSOLE
    before = c.params()
    out = c.feed(line + b"\n").splitlines()
    assert out and END.match(out[-1]), (line, out)
    if out[-1].startswith("ERR"):
        assert len(out) == 1 and c.params() == before, (line, out)
    elif line.split()[:1] == [b"set"]:
        # a successful set shows exactly what the store now holds
        assert c.line(f"get {line.split()[1].decode()}")[0] == out[0]
    else:
        assert c.params() == before, (line, out)


_CONSOLE = clib.Console()
