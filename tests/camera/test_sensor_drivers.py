# SPDX-License-Identifier: MIT
"""The sensor drivers (ps_baremetal/lib bt_sensor, bt_mt9v034, bt_mt9p031) against the register-level
sensor model (pl/sim/sensor), and against numbers taken from the data sheets and the Linux drivers
directly (docs/camera.md, rows MTV-n and MTP-n): expected values here are computed from those facts, not
read back from the driver."""
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.camera.sensors import (
    BUS,
    ID,
    MT9P031,
    MT9V034,
    NACK_ADDR,
    NACK_DATA,
    OK,
    RANGE,
    STOPPED,
    TIMEOUT,
    Bus,
    lib,
    model,
    readout,
)

V_PIXCLK = 26_660_000  # MTV-8: the data sheets' master clock
P_PIXCLK = 96_000_000  # MTP-8


def opened(kind=MT9V034, addr=None, exposure_us=2000, gain_milli=1000):
    ffi, l = lib()
    addr = addr if addr is not None else (0x48 if kind == MT9V034 else 0x5D)
    m = model(kind, addr)
    bus = Bus(m)
    s = ffi.new("bt_sensor *")
    ops = ffi.addressof(l, "bt_mt9v034_ops" if kind == MT9V034 else "bt_mt9p031_ops")
    assert l.bt_sensor_open(s, ops, bus.bus, addr, 0, exposure_us, gain_milli) == OK
    return ffi, l, m, bus, s


def window(ffi, x0, y0, w, h):
    return ffi.new("bt_sensor_window *", {"x0": x0, "y0": y0, "w": w, "h": h})


@pytest.mark.parametrize("kind,addrs", [(MT9V034, (0x48, 0x4C, 0x58, 0x5C)), (MT9P031, (0x5D, 0x48))])
def test_probe_finds_each_sensor_at_each_of_its_addresses(kind, addrs):
    """MTV-1/MTP-1 (addresses), MTV-2/MTP-2 (chip version register 0x00)."""
    ffi, l = lib()
    for addr in addrs:
        m = model(kind, addr)
        s = ffi.new("bt_sensor *")
        assert l.bt_sensor_probe(s, Bus(m).bus, 0, 1000, 1000) == OK
        assert s.addr == addr and ffi.string(s.ops.name).decode() == ("MT9V034" if kind == MT9V034 else "MT9P031")


def test_probe_tells_an_empty_bus_from_an_unknown_chip():
    ffi, l = lib()
    s = ffi.new("bt_sensor *")
    assert l.bt_sensor_probe(s, Bus().bus, 0, 1000, 1000) == BUS
    m = model(MT9V034, 0x4C)
    m.pending[0] = 0x1313  # an MT9V032 rev3 answers (Linux mt9v032.c lists it): not this driver's sensor
    assert l.bt_sensor_probe(s, Bus(m).bus, 0, 1000, 1000) == ID
    assert m.writes == 0  # nothing was written to a chip that is not ours


@pytest.mark.parametrize("kind", [MT9V034, MT9P031])
def test_start_leaves_a_streaming_sensor_with_manual_exposure_and_the_full_window(kind):
    """MTV-4/MTP-4: reset, automatic exposure and gain off (MT9V034 R0xAF = 0), output on (R0x07)."""
    _ffi, l, m, _bus, _s = opened(kind)
    l.bt_sm_frame_end(m)
    f = readout(m)
    full = (752, 480) if kind == MT9V034 else (2592, 1944)
    assert f["streaming"] and not f["auto_exposure"]
    assert (f["x0"], f["y0"], f["w"], f["h"]) == (0, 0, *full)
    assert m.violations == 0


def expected_window(kind, x0, y0, w, h):
    """MTV-5/MTP-5 as Linux's set_selection aligns: origin even (MT9V034: odd sensor column/row, the image
    starting at column 1, row 5; MT9P031: even column/row from 16, 54), size even, inside the frame;
    here: the smallest aligned window that covers the wanted one (clipped to the frame)."""
    fw, fh = (752, 480) if kind == MT9V034 else (2592, 1944)
    # MTV-5: column start at most 752, row start at most 482 (image 751, 477; even: 750, 476)
    mx, my = (750, 476) if kind == MT9V034 else (2590, 1942)
    x1, y1 = min(x0 + w - 1, fw - 1), min(y0 + h - 1, fh - 1)
    ax0, ay0 = min(x0 // 2 * 2, mx), min(y0 // 2 * 2, my)
    aw, ah = (x1 - ax0) // 2 * 2 + 2, (y1 - ay0) // 2 * 2 + 2
    return min(ax0, fw - aw), min(ay0, fh - ah), aw, ah


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 751), st.integers(0, 479), st.integers(1, 800), st.integers(1, 500))
def test_mt9v034_windows_are_aligned_read_one_frame_later_and_keep_the_row_time(x0, y0, w, h):
    ffi, l, m, _bus, s = opened(MT9V034)
    l.bt_sm_frame_end(m)
    before = readout(m)
    got = ffi.new("bt_sensor_window *")
    assert l.bt_sensor_set_window(s, window(ffi, x0, y0, w, h), got) == OK
    want = expected_window(MT9V034, x0, y0, w, h)
    assert (got.x0, got.y0, got.w, got.h) == want
    # MTV-9: written during a frame: that frame is unchanged, the next one has the window
    assert (readout(m)["w"], readout(m)["h"]) == (before["w"], before["h"])
    l.bt_sm_frame_end(m)
    f = readout(m)
    assert (f["x0"], f["y0"], f["w"], f["h"]) == want
    # MTV-6: row time at least 690 clocks, horizontal blanking at least 61 (Linux mt9v032_update_hblank)
    assert f["row_clocks"] == max(want[2] + 61, 690)
    assert m.violations == 0


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2591), st.integers(0, 1943), st.integers(1, 2600), st.integers(1, 2000))
def test_mt9p031_windows_are_aligned_and_written_minus_one(x0, y0, w, h):
    ffi, l, m, _bus, s = opened(MT9P031)
    got = ffi.new("bt_sensor_window *")
    assert l.bt_sensor_set_window(s, window(ffi, x0, y0, w, h), got) == OK
    want = expected_window(MT9P031, x0, y0, w, h)
    assert (got.x0, got.y0, got.w, got.h) == want
    # MTP-3: R0x01 row start, R0x02 column start, R0x03/R0x04 size minus one, R0x05 hblank - 1 (450 - 1)
    assert [m.pending[r] for r in (1, 2, 3, 4, 5)] == [want[1] + 54, want[0] + 16, want[3] - 1, want[2] - 1, 449]
    l.bt_sm_frame_end(m)
    f = readout(m)
    assert (f["x0"], f["y0"], f["w"], f["h"]) == want and m.violations == 0


def test_mt9v034_window_is_one_transaction_of_six_registers():
    """MTV-3: registers auto-increment after 16 bits: R0x01..R0x05 in one write (R0x06, the vertical
    blanking, is unchanged since the start)."""
    ffi, l, m, bus, s = opened(MT9V034)
    bus.log.clear()
    assert l.bt_sensor_set_window(s, window(ffi, 100, 50, 97, 97), ffi.NULL) == OK
    addr, data, rlen = bus.log[0]
    assert addr == 0x48 and rlen == 0 and data[0] == 0x01 and len(data) == 11
    values = [data[1 + 2 * i] << 8 | data[2 + 2 * i] for i in range(5)]
    assert values == [101, 55, 98, 98, 690 - 98]  # column 1 + x0, row 5 + y0, height, width, hblank
    # the window moves: only its origin is written (two registers, 5 bytes); an unchanged window: nothing
    bus.log.clear()
    assert l.bt_sensor_set_window(s, window(ffi, 120, 50, 97, 97), ffi.NULL) == OK
    assert bus.log == [(0x48, bytes([0x01, 0, 121]), 0)]
    bus.log.clear()
    assert l.bt_sensor_set_window(s, window(ffi, 120, 50, 97, 97), ffi.NULL) == OK and bus.log == []
    assert l.bt_sensor_set_window(s, window(ffi, 120, 60, 97, 97), ffi.NULL) == OK
    assert bus.log == [(0x48, bytes([0x02, 0, 65]), 0)]
    l.bt_sm_frame_end(m)
    assert (readout(m)["x0"], readout(m)["y0"], readout(m)["w"]) == (120, 60, 98)


def test_exposure_is_rows_of_the_row_time_and_takes_effect_two_frames_later():
    """MTV-7 (t_INT in rows of R0x04 + R0x05 clocks), MTV-9 (a new integration time: frame n + 2)."""
    ffi, l, m, _bus, s = opened(MT9V034, exposure_us=1000)
    for _ in range(3):
        l.bt_sm_frame_end(m)
    row = readout(m)["row_clocks"]
    assert readout(m)["shutter_rows"] == round(1000e-6 * V_PIXCLK / row)
    assert l.bt_sensor_set_exposure(s, 5000) == OK
    rows = round(5000e-6 * V_PIXCLK / row)
    l.bt_sm_frame_end(m)
    assert readout(m)["shutter_rows"] == round(1000e-6 * V_PIXCLK / row)  # the next frame integrated already
    l.bt_sm_frame_end(m)
    assert readout(m)["shutter_rows"] == rows
    # a narrower window changes the row time: the driver rewrites the shutter to keep 5 ms
    assert l.bt_sensor_set_window(s, window(ffi, 0, 0, 100, 100), ffi.NULL) == OK
    for _ in range(2):
        l.bt_sm_frame_end(m)
    f = readout(m)
    assert f["row_clocks"] == 690 and f["shutter_rows"] == round(5000e-6 * V_PIXCLK / 690)
    assert l.bt_sensor_set_exposure(s, 0) == RANGE


@pytest.mark.parametrize("milli,code", [(1000, 16), (1500, 24), (2000, 32), (4000, 64), (2030, 32)])
def test_mt9v034_gain_register(milli, code):
    """MTV-7: R0x35 analog gain, 16 = 1x .. 64 = 4x (Linux MT9V032_ANALOG_GAIN_MIN/MAX)."""
    _ffi, l, m, _bus, s = opened(MT9V034)
    assert l.bt_sensor_set_gain(s, milli) == OK
    assert m.pending[0x35] == code and s.gain_milli == code * 1000 // 16


@pytest.mark.parametrize("milli,code", [(1000, 8), (1500, 12), (4000, 32), (6000, 0x40 | 24), (5100, 0x40 | 20),
                                        (16000, (128 - 64) << 5 | 0x40 | 32), (128000, (1024 - 64) << 5 | 0x60)])
def test_mt9p031_gain_stages(milli, code):
    """MTP-6: R0x35 as Linux mt9p031_s_ctrl encodes V4L2_CID_GAIN (eighths: up to 32 the second analog
    stage, up to 64 the first doubled, above it the digital stage in steps of 8); the model decodes the
    register into the gain the sensor applies."""
    _ffi, l, m, _bus, s = opened(MT9P031)
    assert l.bt_sensor_set_gain(s, milli) == OK
    assert m.pending[0x35] == code
    l.bt_sm_frame_end(m)
    assert readout(m)["gain_milli"] == s.gain_milli


@pytest.mark.parametrize("kind,bad", [(MT9V034, 999), (MT9V034, 4001), (MT9P031, 128001)])
def test_a_gain_out_of_range_writes_nothing(kind, bad):
    _ffi, l, m, _bus, s = opened(kind)
    writes = m.writes
    assert l.bt_sensor_set_gain(s, bad) == RANGE and m.writes == writes


def test_mt9v034_default_timing_is_the_data_sheets_frame():
    """MTV-8: with the data sheet's default blanking (94 clocks, 45 rows) the full frame takes
    (480 + 45) x (752 + 94) + 4 = 444,154 master clocks (MT9V024 data sheet: 16.66 ms at 26.66 MHz)."""
    _ffi, l, m, _bus, s = opened(MT9V034, exposure_us=100)
    assert l.bt_sensor_set_blanking(s, 94, 45) == OK
    assert round(l.bt_sensor_frame_time(s) * V_PIXCLK) == 444_154
    l.bt_sm_frame_end(m)
    assert readout(m)["frame_clocks"] == 444_154


@pytest.mark.parametrize("w,h,fps", [(2592, 1944, 14), (2048, 1536, 21), (1600, 1200, 31), (1280, 1024, 42),
                                     (1024, 768, 63), (800, 600, 90)])
def test_mt9p031_frame_rates_of_its_data_sheet(w, h, fps):
    """MTP-8: the data sheet's Table 10 (frame rates at 96 MHz, minimum horizontal blanking, default vertical
    blanking, shutter below the frame): within 1.5 % (the table rounds to whole frames a second)."""
    ffi, l, m, _bus, s = opened(MT9P031, exposure_us=100)
    assert l.bt_sensor_set_window(s, window(ffi, 0, 0, w, h), ffi.NULL) == OK
    assert 1 / l.bt_sensor_frame_time(s) == pytest.approx(fps, rel=0.015)
    for _ in range(2):  # the reset value's long exposure leaves the pipeline after two frames (MTP-7)
        l.bt_sm_frame_end(m)
    assert P_PIXCLK / readout(m)["frame_clocks"] == pytest.approx(fps, rel=0.015)


def test_the_thesis_fast_tracking_rates():
    """Thesis 5.1.2: f_ROI 205 Hz with a 360 x 360 window on the MT9P031 (here at the minimum vertical
    blanking of 9 rows, MTP-8)."""
    ffi, l, _m, _bus, s = opened(MT9P031, exposure_us=100)
    assert l.bt_sensor_set_blanking(s, 0, 9) == OK
    assert l.bt_sensor_set_window(s, window(ffi, 1000, 800, 360, 360), ffi.NULL) == OK
    assert 1 / l.bt_sensor_frame_time(s) == pytest.approx(205, rel=0.02)


@pytest.mark.parametrize("status", [NACK_DATA, TIMEOUT, NACK_ADDR])
def test_a_bus_error_is_returned_and_the_old_window_kept(status):
    ffi, l, m, bus, s = opened(MT9V034)
    old = (s.window.x0, s.window.y0, s.window.w, s.window.h)
    bus.fail = (0, status)
    assert l.bt_sensor_set_window(s, window(ffi, 10, 10, 50, 50), ffi.NULL) == BUS
    assert s.last_i2c == status and s.i2c_errors == 1
    assert (s.window.x0, s.window.y0, s.window.w, s.window.h) == old
    l.bt_sm_frame_end(m)
    assert (readout(m)["w"], readout(m)["h"]) == old[2:]  # the sensor saw nothing
    # the next write does not trust what it wrote before the error: all six registers again
    bus.log.clear()
    assert l.bt_sensor_set_window(s, window(ffi, 10, 10, 50, 50), ffi.NULL) == OK
    assert len(bus.log[0][1]) == 13
    l.bt_sm_frame_end(m)
    assert (readout(m)["w"], readout(m)["h"]) == (50, 50)


def test_a_driver_that_is_not_started_refuses():
    ffi, l = lib()
    s = ffi.new("bt_sensor *")
    assert l.bt_sensor_set_window(s, window(ffi, 0, 0, 10, 10), ffi.NULL) == STOPPED
    assert l.bt_sensor_set_exposure(s, 100) == STOPPED
    assert l.bt_sensor_set_gain(s, 1000) == STOPPED


def test_the_model_takes_a_register_only_with_both_bytes_and_increments_the_address():
    """MTV-3/MTP-3, the model itself: a trailing single byte changes nothing; reads auto-increment."""
    ffi, l = lib()
    m = model(MT9V034, 0x48)
    w = ffi.new("uint8_t[]", bytes([0x05, 0x00, 0x70, 0x00]))
    assert l.bt_sm_xfer(m, 0x48, w, 4, ffi.NULL, 0) == 0
    assert m.pending[0x05] == 0x70 and m.pending[0x06] == 45
    r = ffi.new("uint8_t[4]")
    ptr = ffi.new("uint8_t[]", bytes([0x03]))
    assert l.bt_sm_xfer(m, 0x48, ptr, 1, r, 4) == 0
    assert bytes(r) == bytes([0x01, 0xE0, 0x02, 0xF0])  # R0x03 = 480, R0x04 = 752
    assert l.bt_sm_xfer(m, 0x49, ptr, 1, r, 2) == -1


# MTP-10: the MT9P031's PLL limits (Linux mt9p031.c mt9p031_clk_setup; an even P1 as aptina-pll.c uses)
PLL = {"ext": (6e6, 27e6), "int": (2e6, 13.5e6), "vco": (180e6, 360e6), "pix_max": 96e6, "n": (1, 64),
       "m": (16, 255), "p1": (1, 128)}


def pll_ok(ext: int, m: int, n: int, p1: int) -> bool:
    return (PLL["n"][0] <= n <= PLL["n"][1] and PLL["m"][0] <= m <= PLL["m"][1] and PLL["p1"][0] <= p1 <= PLL["p1"][1]
            and p1 % 2 == 0 and PLL["int"][0] <= ext / n <= PLL["int"][1]
            and PLL["vco"][0] <= ext * m / n <= PLL["vco"][1] and ext * m / (n * p1) <= PLL["pix_max"])


def pll_best(ext: int) -> float:
    """Brute force over the limits: the fastest pixel clock up to 96 MHz."""
    return max((ext * m / (n * p1) for n in range(1, 65) for p1 in range(2, 129, 2) for m in range(16, 256)
                if pll_ok(ext, m, n, p1)), default=0.0)


@pytest.mark.parametrize("ext", [6_000_000, 10_000_000, 12_000_000, 13_500_000, 20_000_000, 24_000_000,
                                 25_000_000, 26_660_000, 27_000_000, 7_372_800, 19_200_000])
def test_the_pll_meets_its_limits_and_is_as_fast_as_they_allow(ext):
    ffi, l = lib()
    p = ffi.new("bt_sensor_pll *")
    assert l.bt_mt9p031_pll(ext, P_PIXCLK, p) == OK
    assert pll_ok(ext, p.m, p.n, p.p1), (p.m, p.n, p.p1)
    assert p.pix_hz == int(ext * p.m / (p.n * p.p1))
    assert abs(p.pix_hz - pll_best(ext)) < 1, (p.pix_hz, pll_best(ext))


@pytest.mark.parametrize("ext", [5_999_999, 27_000_001, 0])
def test_the_pll_refuses_a_clock_outside_its_input_range(ext):
    ffi, l = lib()
    assert l.bt_mt9p031_pll(ext, P_PIXCLK, ffi.new("bt_sensor_pll *")) == RANGE


def test_start_sets_up_the_pll_from_a_24_mhz_extclk_as_linux_does():
    """MTP-10: R0x10 powered (0x0051), R0x11 = M << 8 | (N - 1), R0x12 = P1 - 1, at least 1 ms (Linux
    usleep_range(1000, 2000)) before R0x10 = 0x0053 uses it: on the bus at the sensor's 400 kHz maximum
    at least 400 bit times between the two writes. The model's PLL then gives 96 MHz."""
    ffi, l = lib()
    m = model(MT9P031, 0x5D)
    m.extclk_hz = 24_000_000
    bus = Bus(m)
    s = ffi.new("bt_sensor *")
    assert l.bt_sensor_open(s, ffi.addressof(l, "bt_mt9p031_ops"), bus.bus, 0x5D, 24_000_000, 2000, 1000) == OK
    assert s.pixclk_hz == P_PIXCLK and readout(m)["pixclk_hz"] == P_PIXCLK and m.violations == 0
    assert m.live[0x10] == 0x0053
    cfg1, cfg2 = m.live[0x11], m.live[0x12]
    assert pll_ok(24e6, cfg1 >> 8, (cfg1 & 0x3F) + 1, cfg2 + 1)
    writes = [(i, d) for i, (_a, d, _r) in enumerate(bus.log) if d[:1] == b"\x10" and len(d) == 3]
    (on, _), (use, _) = writes[0], writes[-1]
    assert writes[0][1] == b"\x10\x00\x51" and writes[-1][1] == b"\x10\x00\x53"

    def bits(wlen, rlen):  # start, address + bytes with their acknowledges, repeated start for a read, stop
        return 1 + 9 * (1 + wlen) + (1 + 9 * (1 + rlen) if rlen else 0) + 1
    assert sum(bits(len(d), r) for _a, d, r in bus.log[on + 1:use]) >= 400
    # the frame time follows the PLL's clock: a 2592 x 1944 frame as at 96 MHz (MTP-8, Table 10: 14 fps)
    assert abs(1 / l.bt_sensor_frame_time(s) - 14.0) < 0.3


def clocked(kind: int, addr: int, extclk: int):
    """A sensor model fed extclk, opened by the driver told the same clock: (ffi, lib, model, sensor, status)."""
    ffi, l = lib()
    m = model(kind, addr)
    m.extclk_hz = extclk
    s = ffi.new("bt_sensor *")
    ops = ffi.addressof(l, "bt_mt9v034_ops" if kind == MT9V034 else "bt_mt9p031_ops")
    return ffi, l, m, s, l.bt_sensor_open(s, ops, Bus(m).bus, addr, extclk, 2000, 1000)


def test_an_extclk_above_the_pll_input_runs_the_sensor_at_extclk():
    ffi, l, m, s, rc = clocked(MT9P031, 0x5D, 48_000_000)
    assert rc == OK
    assert s.pixclk_hz == 48_000_000 and readout(m)["pixclk_hz"] == 48_000_000 and m.live[0x10] == 0x0050
    assert l.bt_sensor_open(s, ffi.addressof(l, "bt_mt9p031_ops"), Bus(m).bus, 0x5D, 100_000_000, 2000, 1000) == RANGE
    assert l.bt_sensor_probe(s, Bus(model(MT9P031, 0x5D)).bus, 5_000_000, 2000, 1000) == RANGE


def test_the_model_counts_a_pll_used_before_it_was_powered():
    ffi, l = lib()
    m = model(MT9P031, 0x5D)
    m.extclk_hz = 24_000_000
    for data in (bytes([0x11, 0x10, 0x01]), bytes([0x12, 0x00, 0x01]), bytes([0x10, 0x00, 0x53])):
        assert l.bt_sm_xfer(m, 0x5D, data, len(data), ffi.NULL, 0) == 0
    assert m.violations == 1 and m.last_violation == 0x10
    assert readout(m)["pixclk_hz"] == 96_000_000  # 24 MHz x 16 / (2 x 2), the settings themselves are valid


def test_the_mt9v034_runs_at_its_sysclk():
    """MTV-8: the row time is counted in master clocks, PIXCLK follows SYSCLK."""
    _ffi, l, m, s, rc = clocked(MT9V034, 0x48, 25_000_000)
    assert rc == OK
    assert s.pixclk_hz == 25_000_000 and readout(m)["pixclk_hz"] == 25_000_000
    assert abs(l.bt_sensor_row_time(s) - (752 + 61) / 25e6) < 1e-12
