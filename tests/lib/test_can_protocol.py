# SPDX-License-Identifier: MIT
"""The C CAN codec (bt_can_proto) against the DBC with cantools, and against a second decoder here."""
import math
import struct

import cantools
import pytest
from blobtrack.board import clib
from blobtrack.board.links import param_signals
from blobtrack.workspace import ROOT
from hypothesis import example, given, settings
from hypothesis import strategies as st

DBC = cantools.database.load_file(str(ROOT / "ps_baremetal/lib/proto/blobtrack.dbc"))
ffi, lib = clib.ffi_lib()
BASE = 0x100


def frame_bytes(f) -> bytes:
    return bytes(f.data[0:f.dlc])


def bits(data: bytes, start: int, length: int, signed=False) -> int:
    """The second decoder: an Intel-order signal straight from the payload bits."""
    v = int.from_bytes(data.ljust(8, b"\0"), "little") >> start & ((1 << length) - 1)
    return v - (1 << length) if signed and v >> (length - 1) else v


def c_pose(robot, x, y, angle, counter, lost, init, corr):
    p = ffi.new("bt_can_pose *", {"robot": robot, "x_um": x, "y_um": y, "angle_deg": angle, "counter": counter,
                                  "lost": lost, "initialising": init, "corrected": corr})
    f = ffi.new("bt_can_frame *")
    lib.bt_can_pose_encode(BASE, p, f)
    return f


UM = st.floats(min_value=-524288.0, max_value=524287.75, allow_nan=False)


@settings(max_examples=400, deadline=None)
@given(robot=st.integers(0, 15), x=UM, y=UM, angle=st.floats(-1e4, 1e4, allow_nan=False),
       counter=st.integers(0, 2**32 - 1), lost=st.integers(0, 1), init=st.integers(0, 1), corr=st.integers(0, 1))
def test_pose_encoded_in_c_decodes_with_cantools_and_the_second_decoder(robot, x, y, angle, counter, lost, init, corr):
    f = c_pose(robot, x, y, angle, counter, lost, init, corr)
    assert f.id == BASE + robot and f.dlc == 8
    msg = DBC.get_message_by_frame_id(f.id)
    assert msg.name == f"POSE_{robot}"
    d = msg.decode(frame_bytes(f))
    assert d["x"] == pytest.approx(x, abs=0.125) and d["y"] == pytest.approx(y, abs=0.125)
    want_angle = math.floor((angle % 360.0) / 0.1 + 0.5) % 3600 * 0.1  # the encoder rounds half up
    assert d["angle"] == pytest.approx(want_angle, abs=1e-6)
    assert (d["counter"], d["lost"], d["initialising"], d["corrected"]) == (counter % 32, lost, init, corr)
    raw = frame_bytes(f)
    assert bits(raw, 0, 22, True) * 0.25 == d["x"] and bits(raw, 22, 22, True) * 0.25 == d["y"]
    assert bits(raw, 44, 12) == round(d["angle"] / 0.1) and bits(raw, 56, 5) == counter % 32  # exact tenths
    # and the C decoder reads back what it wrote
    back = ffi.new("bt_can_pose *")
    assert lib.bt_can_pose_decode(BASE, f, back) == 0
    assert (back.x_um, back.y_um, back.counter) == (d["x"], d["y"], counter % 32)


@pytest.mark.parametrize("x", [-1e9, -524288.0, 524287.75, 1e9, math.nan])
def test_pose_limits_saturate(x):
    d = DBC.decode_message(BASE, frame_bytes(c_pose(0, x, 0, 0, 0, 0, 0, 0)))
    want = 0 if math.isnan(x) else min(max(x, -524288.0), 524287.75)
    assert d["x"] == want


@settings(max_examples=300, deadline=None)
@given(frame=st.integers(0, 2**32 - 1), flags=st.integers(0, 127), regions=st.integers(0, 2**32 - 1),
       latency=st.integers(0, 2**32 - 1), dropped=st.integers(0, 2**32 - 1))
def test_frame_status_encoded_in_c_decodes_with_cantools(frame, flags, regions, latency, dropped):
    s = ffi.new("bt_can_frame_status *", {"frame": frame, "flags": flags, "regions": regions, "latency": latency,
                                          "fifo_dropped": dropped})
    f = ffi.new("bt_can_frame *")
    lib.bt_can_status_encode(s, f)
    d = DBC.decode_message(f.id, frame_bytes(f))
    assert d == {"frame": frame % 65536, "flags": flags, "regions": min(regions, 255),
                 "latency": min(latency, 2**24 - 1), "fifo_dropped": min(dropped, 255)}
    assert bits(frame_bytes(f), 32, 24) == min(latency, 2**24 - 1)


def send(cfg, frame_id, data: bytes, dlc=None):
    rx = ffi.new("bt_can_frame *", {"id": frame_id, "dlc": len(data) if dlc is None else dlc})
    for i, b in enumerate(data[:8]):
        rx.data[i] = b
    reply = ffi.new("bt_can_frame *")
    act = ffi.new("bt_can_actions *")
    handled = lib.bt_can_command(cfg, rx, reply, act)
    return handled, (DBC.decode_message(reply.id, frame_bytes(reply)) if handled else None), act


def fresh_config():
    cfg = ffi.new("bt_config *")
    lib.bt_config_defaults(cfg)
    return cfg


def snapshot(cfg):
    return bytes(ffi.buffer(cfg))


COMMANDS = {
    1: ("threshold", st.integers(0, 255), lambda c: c.threshold),
    2: ("min_count", st.integers(1, 2**32 - 1), lambda c: c.min_count),
    3: ("max_count", st.integers(1, 2**32 - 1), lambda c: c.max_count),
    6: ("robots", st.integers(0, 255), lambda c: c.robots),
    9: ("weight_offset", st.integers(0, 255), lambda c: c.weight_offset),
}


@settings(max_examples=400, deadline=None)
@given(cmd=st.sampled_from(sorted(COMMANDS)), data=st.data())
def test_commands_encoded_with_cantools_take_effect_or_change_nothing(cmd, data):
    name, values, get = COMMANDS[cmd]
    value = data.draw(values)
    cfg = fresh_config()
    before = snapshot(cfg)
    payload = DBC.encode_message("COMMAND", {"cmd": cmd, name: value}, strict=False)  # a host may send anything
    handled, reply, act = send(cfg, 0x080, payload)
    assert handled == 1 and reply["reply_cmd"] == cmd
    valid = {1: value <= 255, 2: value <= 0xFFFFFFFF, 3: True, 6: 1 <= value <= 16, 9: value <= 1}[cmd]
    if valid:
        assert reply["result"] == 0 and get(cfg) == value and reply["value"] == value and act.config_changed
    else:
        assert reply["result"] == 2 and snapshot(cfg) == before and not act.config_changed


def test_roi_reinit_status_and_malformed_commands():
    cfg = fresh_config()
    _, r, _ = send(cfg, 0x080, DBC.encode_message("COMMAND", {"cmd": 4, "roi_x0": 10, "roi_y0": 20}))
    assert r["result"] == 0 and (cfg.roi_x0, cfg.roi_y0) == (10, 20) and r["value"] == 10 | 20 << 16
    _, r, _ = send(cfg, 0x080, DBC.encode_message("COMMAND", {"cmd": 5, "roi_x1": 5, "roi_y1": 500}, strict=False))
    assert r["result"] == 2 and (cfg.roi_x1, cfg.roi_y1) == (65535, 65535)  # x1 < x0: refused
    _, r, act = send(cfg, 0x080, bytes([7]))
    assert r["result"] == 0 and act.reinit
    _, r, act = send(cfg, 0x080, bytes([8]))
    assert r["result"] == 0 and act.status  # the application then sends FRAME_STATUS and TRACKER_STATUS
    before = snapshot(cfg)
    for data, result in ((bytes([200, 1, 2]), 1), (bytes([0]), 1), (bytes([2, 1]), 3), (b"", 3)):
        handled, r, _ = send(cfg, 0x080, data)
        assert handled and r["result"] == result, (data, r)
    assert snapshot(cfg) == before
    handled, r, _ = send(cfg, 0x123, bytes(8))  # not a command: the application counts it as unknown
    assert handled == 0 and snapshot(cfg) == before


def test_dbc_layout_is_the_one_the_docs_promise():
    pose = DBC.get_message_by_name("POSE_0")
    assert pose.frame_id == BASE and pose.length == 8
    assert {s.name: (s.start, s.length, s.is_signed, s.scale) for s in pose.signals}["x"] == (0, 22, True, 0.25)
    assert [m.frame_id for m in DBC.messages if m.name.startswith("POSE_")] == list(range(BASE, BASE + 16))
    assert DBC.get_message_by_name("COMMAND").frame_id == 0x080 and DBC.get_message_by_name("REPLY").frame_id == 0x081
    assert DBC.get_message_by_name("FRAME_STATUS").frame_id == 0x120
    assert DBC.get_message_by_name("TRACKER_STATUS").frame_id == 0x121
    assert DBC.get_message_by_name("LINK_STATUS").frame_id == 0x122


@settings(max_examples=200, deadline=None)
@given(vals=st.lists(st.integers(0, 2**32 - 1), min_size=8, max_size=8), state=st.integers(0, 4),
       up=st.integers(0, 1))
def test_tracker_status_encoded_in_c_decodes_with_cantools(vals, state, up):
    names = ("tec", "rec", "errors", "state", "up", "state_changes", "bus_off", "tx_dropped")
    vals = [vals[0], vals[1], vals[2], state, up, vals[5], vals[6], vals[7]]
    s = ffi.new("bt_can_tracker_status *", dict(zip(names, vals)))
    f = ffi.new("bt_can_frame *")
    lib.bt_can_tracker_encode(s, f)
    d = DBC.decode_message(f.id, frame_bytes(f))
    assert d == {"tec": min(vals[0], 255), "rec": min(vals[1], 255), "can_errors": min(vals[2], 65535),
                 "can_state": state, "can_up": up, "state_changes": vals[5] % 4096, "bus_off": min(vals[6], 255),
                 "tx_dropped": min(vals[7], 255)}
    # a second decoder, from the DBC's bit positions by hand
    data = frame_bytes(f)
    assert f.id == 0x121 and bits(data, 16, 16) == min(vals[2], 65535) and bits(data, 32, 3) == state
    assert bits(data, 35, 1) == up and bits(data, 36, 12) == vals[5] % 4096


@settings(max_examples=200, deadline=None)
@given(vals=st.lists(st.integers(0, 2**32 - 1), min_size=5, max_size=5))
def test_link_status_encoded_in_c_decodes_with_cantools(vals):
    names = ("unknown", "uart_errors", "console_dropped", "init_failures", "restarts")
    s = ffi.new("bt_can_link_status *", dict(zip(names, vals)))
    f = ffi.new("bt_can_frame *")
    lib.bt_can_link_encode(s, f)
    d = DBC.decode_message(f.id, frame_bytes(f))
    assert d == {"unknown": min(vals[0], 65535), "uart_errors": min(vals[1], 65535),
                 "console_dropped": min(vals[2], 65535), "can_init_failures": min(vals[3], 255),
                 "can_restarts": min(vals[4], 255)}
    assert f.id == 0x122 and bits(frame_bytes(f), 48, 8) == min(vals[3], 255)


def second_decoder_param_reply(data: bytes) -> dict:
    import struct

    out = {"param_cmd": bits(data, 0, 8), "param_result": bits(data, 8, 8), "param": bits(data, 16, 8),
           "index": bits(data, 24, 3), "count": bits(data, 27, 3), "is_integer": bits(data, 30, 1)}
    if out["is_integer"]:
        out["int_value"] = bits(data, 32, 32)
    else:
        out["value"] = struct.unpack("<f", data[4:8])[0]
    return out


INT_PARAMS = {"threshold", "weight", "min_count", "max_count", "roi", "line_width", "can_bitrate", "can_base",
              "robots", "lost_limit", "roi_half", "exposure"}  # docs/protocol.md: exact over CAN (command 12, int_value)


def param_send(cfg, cmd, param, index, value=0.0):
    payload = DBC.encode_message("COMMAND", param_signals(cmd, param, index, value), strict=False)
    rx = ffi.new("bt_can_frame *", {"id": 0x080, "dlc": len(payload)})
    for i, b in enumerate(payload):
        rx.data[i] = b
    reply, act = ffi.new("bt_can_frame *"), ffi.new("bt_can_actions *")
    assert lib.bt_can_command(cfg, rx, reply, act) == 1
    assert reply.id == 0x082 and reply.dlc == 8
    data = frame_bytes(reply)
    by_dbc = DBC.decode_message(0x082, data, decode_choices=False)
    second = second_decoder_param_reply(data)
    nan = "value" in second and math.isnan(second["value"]) and math.isnan(by_dbc["value"])
    assert by_dbc == second or nan
    second["now"] = second.get("int_value", second.get("value"))
    return second, act


def test_the_dbc_names_every_parameter_in_the_order_of_the_c_store():
    names = clib.param_names()
    for msg, sig in (("COMMAND", "set_param"), ("COMMAND", "get_param"), ("COMMAND", "seti_param"),
                     ("PARAM_REPLY", "param")):
        choices = DBC.get_message_by_name(msg).get_signal_by_name(sig).choices
        assert [str(choices[i]) for i in range(len(names))] == list(names) and len(choices) == len(names)


@settings(max_examples=400, deadline=None)
@given(param=st.integers(0, 20), index=st.integers(0, 5), cmd=st.sampled_from([10, 12]),
       value=st.one_of(st.floats(allow_nan=True, width=32), st.integers(-10, 70000).map(float),
                       st.integers(0, 2**32 - 1).map(float)))
@example(param=2, index=0, cmd=10, value=16777217.0)  # not a float32: found by hypothesis once
def test_any_parameter_over_can_takes_effect_or_changes_nothing(param, index, cmd, value):
    names = clib.param_names()
    if cmd == 12:
        if not (math.isfinite(value) and 0 <= value < 2**32):
            return
        value = float(int(value))
    else:  # command 10 carries a float32: the value that arrives is the rounded one (2^24 + 1 -> 2^24)
        value = struct.unpack("<f", struct.pack("<f", value))[0]
    cfg = fresh_config()
    before = snapshot(cfg)
    arity = {"roi": 4, "distortion_c": 2, "led_spacing": 2}
    reply, act = param_send(cfg, cmd, param, index, value)
    assert reply["param_cmd"] == cmd and reply["param"] == param
    if param >= len(names) or index >= arity.get(names[param], 1):
        assert reply["param_result"] == 4 and snapshot(cfg) == before and not act.config_changed
        return
    name = names[param]
    assert reply["count"] == arity.get(name, 1) and reply["is_integer"] == (name in INT_PARAMS)
    # the console's store decides: accepted exactly when bt_config_set accepts the same values
    ref = fresh_config()
    vals = ffi.new("bt_values *")
    lib.bt_config_get(ref, param, vals)
    vals.v[index] = value
    ok = lib.bt_config_set(ref, param, vals) == 0
    if ok:
        assert reply["param_result"] == 0 and act.config_changed and snapshot(cfg) == snapshot(ref)
        assert reply["now"] == value or math.isclose(reply["now"], value, rel_tol=1e-6)
        got, _ = param_send(cfg, 11, param, index)
        assert got["param_result"] == 0 and got["now"] == reply["now"]
        assert act.reinit == (name == "robots")
    else:
        assert reply["param_result"] == 2 and snapshot(cfg) == before and not act.config_changed


def test_param_get_reads_the_defaults_exactly_and_short_commands_are_refused():
    cfg = fresh_config()
    names = clib.param_names()
    r, _ = param_send(cfg, 11, names.index("threshold"), 0)
    assert (r["param_result"], r["now"], r["count"], r["is_integer"]) == (0, 128, 1, 1)
    r, _ = param_send(cfg, 11, names.index("max_count"), 0)
    assert r["now"] == 2**32 - 1  # exact: an integer parameter is not rounded to single precision
    r, _ = param_send(cfg, 11, names.index("roi"), 3)
    assert r["param_result"] == 0 and r["count"] == 4
    r, _ = param_send(cfg, 11, names.index("distortion_k"), 0)
    assert r["is_integer"] == 0 and r["now"] == 0.0
    for data in (bytes([10, 0, 0, 0, 0, 0]), bytes([11, 0]), bytes([12, 0, 0, 0, 0, 0])):  # one byte short each
        handled, rep, _ = send(cfg, 0x080, data)
        assert handled and rep["result"] == 3
