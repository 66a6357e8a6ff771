# SPDX-License-Identifier: MIT
"""The application (ps_baremetal/app, the same C as every platform) built for the host on a platform
the test provides: an IP register file written from docs/registers.md (blobtrack.regs), a console and
a CAN log. Checks what the application does with the user's roi, with flagged frames and with a
parameter the platform sets itself."""
import pytest
from blobtrack import regs
from blobtrack.board.clib import HEADERS, SOURCES, shared_library
from blobtrack.workspace import ROOT
from cffi import FFI

from tests.camera.sensors import MODEL_CDEF

APP = ROOT / "ps_baremetal/app"
SHIM = ROOT / "tests/lib/host/app_shim.c"
MODEL = ROOT / "pl/sim/sensor"
ffi = FFI()
ffi.cdef(MODEL_CDEF + """
typedef struct { uint32_t id; uint8_t dlc; uint8_t data[8]; } bt_can_frame;
typedef struct { uint32_t tec, rec, errors, bus_off, state, up, state_changes, init_failures, restarts; } bt_can_health;
typedef struct {
    void *ctx;
    uint32_t (*ip_read)(void *ctx, uint32_t offset);
    void (*ip_write)(void *ctx, uint32_t offset, uint32_t value);
    int (*can_send)(void *ctx, const bt_can_frame *f);
    int (*can_recv)(void *ctx, bt_can_frame *f);
    void (*can_status)(void *ctx, bt_can_health *h);
    int (*can_set_bitrate)(void *ctx, uint32_t bitrate);
    size_t (*uart_read)(void *ctx, uint8_t *buf, size_t max);
    size_t (*uart_write)(void *ctx, const char *text, size_t len);
    uint64_t (*time_ns)(void *ctx);
    uint32_t (*uart_errors)(void *ctx);
    const void *camera_i2c;
    uint32_t camera_extclk_hz;
} bt_platform;
typedef struct {
    uint32_t frames, regions, fifo_dropped, records_lost, cam_lost, frames_flagged, frames_untracked, poses, reinits;
    uint32_t can_tx, can_rx, can_unknown, can_tx_dropped, can_errors, can_bus_off, uart_errors, uart_overruns, tec, rec;
    uint32_t can_state, can_state_changes, can_init_failures, can_restarts;
    uint32_t camera_errors;
} bt_counters;
bt_sensor_model *shim_sensor(int kind, uint8_t addr);
bt_platform *shim_platform(void);
int shim_init(uint32_t w, uint32_t h);
int shim_poll(void);
int shim_irq(int max_items);
const bt_counters *shim_counters(void);
""")
W, H = 640, 480


class Ip:
    """The IP's registers (docs/registers.md): identity, size, read-write configuration, the result window
    showing one item at a time, command.pop."""

    def __init__(self):
        self.regs = {regs.address("id"): regs.IP_ID, regs.address("version"): 0x200,
                     regs.address("size"): W | H << 16}
        self.items: list[tuple[int, list[int]]] = []  # (kind, words)
        self.writes: list[tuple[int, int]] = []

    def read(self, off):
        if off == regs.address("result_kind"):
            return self.items[0][0] if self.items else regs.RESULT_KIND_NONE
        if regs.RESULT_BASE <= off < regs.RESULT_BASE + 4 * regs.RESULT_LENGTH:
            words = self.items[0][1] if self.items else []
            i = (off - regs.RESULT_BASE) // 4
            return words[i] if i < len(words) else 0
        return self.regs.get(off, 0)

    def write(self, off, v):
        self.writes.append((off, v))
        if off == regs.address("command"):
            if v & 2 and self.items:  # pop
                self.items.pop(0)
            return
        self.regs[off] = v


def region_words(x, y, frame, n=12):
    w = [0] * regs.RESULT_LENGTH
    w[regs.REGION_FRAME_WORD] = frame

    def put(word, v):
        w[word], w[word + 1] = v & 0xFFFFFFFF, v >> 32
    put(regs.REGION_COUNT_WORD, n)
    put(regs.REGION_SUM_X_WORD, x * n)
    put(regs.REGION_SUM_Y_WORD, y * n)
    for name, v in (("MIN_X", x), ("MAX_X", x), ("MIN_Y", y), ("MAX_Y", y)):
        put(getattr(regs, f"REGION_{name}_WORD"), v)
    return w


def record_words(frame, flags=0, fifo_dropped=0, regions=2):
    w = [0] * (regs.RECORD_CYCLE_DONE_WORD + 1)
    w[regs.RECORD_FRAME_WORD], w[regs.RECORD_FLAGS_WORD] = frame, flags
    w[regs.RECORD_REGIONS_WORD], w[regs.RECORD_FIFO_DROPPED_WORD] = regions, fifo_dropped
    w[regs.RECORD_CYCLE_START_WORD], w[regs.RECORD_CYCLE_LAST_WORD], w[regs.RECORD_CYCLE_DONE_WORD] = 1000, 2000, 2100
    return w


@pytest.fixture
def app():
    lib = ffi.dlopen(str(shared_library("btapphost", [*SOURCES, *sorted((APP / "source").glob("*.c")), SHIM, MODEL / "bt_sensor_model.c"],
                                        [*HEADERS, *sorted((APP / "include").glob("*.h")), MODEL / "bt_sensor_model.h"],
                                        [ROOT / "ps_baremetal/lib/include", APP / "include", ROOT / "ps_baremetal/include", MODEL])))
    ip, out, can, console_in = Ip(), [], [], bytearray()
    keep = {
        "ip_read": ffi.callback("uint32_t(void *, uint32_t)", lambda _c, off: ip.read(off)),
        "ip_write": ffi.callback("void(void *, uint32_t, uint32_t)", lambda _c, off, v: ip.write(off, v)),
        "can_send": ffi.callback("int(void *, const bt_can_frame *)",
                                 lambda _c, f: can.append((f.id, bytes(f.data)[:f.dlc])) or 0),
        "can_recv": ffi.callback("int(void *, bt_can_frame *)", lambda _c, f: 0),
        "uart_write": ffi.callback("size_t(void *, const char *, size_t)",
                                   lambda _c, t, n: out.append(ffi.string(t, n).decode()) or n),
        "time_ns": ffi.callback("uint64_t(void *)", lambda _c: 0),
    }

    def uart_read(_c, buf, mx):
        n = min(mx, len(console_in))
        ffi.memmove(buf, bytes(console_in[:n]), n)
        del console_in[:n]
        return n
    keep["uart_read"] = ffi.callback("size_t(void *, uint8_t *, size_t)", uart_read)
    p = lib.shim_platform()
    for k, cb in keep.items():
        setattr(p, k, cb)

    class App:
        def __init__(self):
            self.lib, self.ip, self.out, self.can, self.keep = lib, ip, out, can, keep

        def console(self, line: bytes) -> list[str]:
            out.clear()
            console_in.extend(line + b"\n")
            while lib.shim_poll():
                pass
            return "".join(out).splitlines()
    return App()


def test_the_users_roi_bounds_the_window_the_ip_gets(app):
    """The roi parameter reaches the IP: the full-frame window after start-up is cut to it."""
    assert app.lib.shim_init(0, 0) == 0
    assert app.ip.regs[regs.address("roi_end")] == (W - 1) | (H - 1) << 16  # the default: everything
    assert app.console(b"set roi 10 20 300 200") == ["roi 10 20 300 200", "OK"]
    assert app.ip.regs[regs.address("roi_start")] == 10 | 20 << 16
    assert app.ip.regs[regs.address("roi_end")] == 300 | 200 << 16


@pytest.mark.parametrize("flags,dropped", [(1 << regs.RECORD_FLAG_TRUNCATED_BIT, 0),
                                           (1 << regs.RECORD_FLAG_TOO_LARGE_BIT, 0),
                                           (1 << regs.RECORD_FLAG_MERGED_BIT, 0), (0, 1)],
                         ids=["truncated", "too-large", "merged", "fifo-dropped"])
def test_a_frame_with_wrong_or_missing_regions_is_reported_not_tracked(app, flags, dropped):
    """Its FRAME_STATUS goes out with the flags; no pose comes from it, it is counted as untracked."""
    assert app.lib.shim_init(0, 0) == 0
    assert app.console(b"set robots 1") == ["robots 1", "OK"]
    app.can.clear()
    app.ip.items = [(regs.RESULT_KIND_REGION, region_words(100, 100, 0)), (regs.RESULT_KIND_REGION, region_words(110, 100, 0)),
                    (regs.RESULT_KIND_FRAME, record_words(0, flags, dropped))]
    app.lib.shim_irq(0)
    ids = [i for i, _ in app.can]
    assert ids == [0x120] and app.lib.shim_counters().frames_untracked == 1
    # the same frame unflagged gives the robot's pose
    app.ip.items = [(regs.RESULT_KIND_REGION, region_words(100, 100, 1)), (regs.RESULT_KIND_REGION, region_words(110, 100, 1)),
                    (regs.RESULT_KIND_FRAME, record_words(1))]
    app.lib.shim_irq(0)
    assert 0x100 in [i for i, _ in app.can] and app.lib.shim_counters().frames_untracked == 1


def test_a_parameter_the_platform_sets_is_refused_with_a_reason(app):
    """No can_set_bitrate (blobtrackd: the kernel's `ip link` sets it): a new bit rate is an error, its
    own value is accepted (a saved configuration still loads)."""
    assert app.lib.shim_init(0, 0) == 0
    reply = app.console(b"set can_bitrate 500000")
    assert reply[-1].startswith("ERR 8") and "platform" in reply[-1]
    assert app.console(b"set can_bitrate 1000000") == ["can_bitrate 1000000", "OK"]
    assert app.console(b"get can_bitrate") == ["can_bitrate 1000000", "OK"]


V_PIXCLK = 26_660_000  # docs/camera.md MTV-8


def record_at(frame, start, last, regions=2):
    w = record_words(frame, regions=regions)
    w[regs.RECORD_CYCLE_START_WORD], w[regs.RECORD_CYCLE_LAST_WORD], w[regs.RECORD_CYCLE_DONE_WORD] = start, last, last + 50
    return w


def frame_of(app, frame, leds, start, last, now):
    """the IP's items of one frame (LED regions at leds, in the frame's coordinates), served at `now`"""
    app.ip.regs[regs.address("cycle_counter")] = now
    app.ip.items = [(regs.RESULT_KIND_REGION, region_words(x, y, frame)) for x, y in leds]
    app.ip.items.append((regs.RESULT_KIND_FRAME, record_at(frame, start, last, len(leds))))
    app.can.clear()
    app.lib.shim_irq(0)
    return [(i, d) for i, d in app.can if 0x100 <= i < 0x110]


def pose_x_px(data):
    """POSE_i.x (the DBC: bits 0..21, signed, 0.25 um) in 6 um pixels; None for a pose marked lost (bit 61:
    it repeats the last known one)"""
    bits = int.from_bytes(data, "little")
    if bits >> 61 & 1:
        return None
    raw = bits & (1 << 22) - 1
    return (raw - (1 << 22) if raw >> 21 else raw) * 0.25 / 6.0


def test_the_camera_sensor_gets_exposure_and_gain_and_refuses_what_it_cannot_do(app):
    """With a sensor on the platform's camera bus (the register-level MT9V034 model) the application finds it,
    turns its automatic exposure off, and sets exposure (rows of the row time, docs/camera.md MTV-7) and gain
    (R0x35 = 16 x gain, at most 4x: a larger gain is refused as out of range)."""
    m = app.lib.shim_sensor(0, 0x48)
    assert app.lib.shim_init(0, 0) == 0
    assert any(ln.startswith("camera: MT9V034") for ln in app.out)
    assert m.pending[0xAF] == 0 and m.pending[0x07] & 0x80  # AEC/AGC off, output on (MTV-4)
    assert app.console(b"set exposure 4000") == ["exposure 4000", "OK"]
    row = 640 + 61  # the IP's 640 columns, minimum horizontal blanking (690 - 640 < 61): MTV-6
    assert m.pending[0x0B] == round(4000e-6 * V_PIXCLK / row)
    assert app.console(b"set gain 2.5") == ["gain 2.5", "OK"] and m.pending[0x35] == 40
    assert app.console(b"set gain 8")[-1].startswith("ERR 2") and m.pending[0x35] == 40
    assert m.violations == 0 and app.lib.shim_counters().camera_errors == 0


def test_a_sensor_window_is_used_for_the_frame_after_the_one_it_was_written_in(app):
    """bt_sensor.h / MTV-9: the sensor latches its window when a frame's readout ends, so a window the
    application writes after frame k's record applies from frame k + 2; the regions of frame k + 1 are
    still in the old window's coordinates. A frame whose predecessor's record is missing, or whose window
    write ended too close to the previous frame's end to tell, is reported and not tracked. The first
    frame after the start is integrated with the reset's shutter (the shutter takes effect a frame after
    the window): not tracked either."""
    m = app.lib.shim_sensor(0, 0x48)
    app.ip.regs[regs.address("cycle_counter")] = 1000
    assert app.lib.shim_init(0, 0) == 0
    assert app.console(b"set robots 1") == ["robots 1", "OK"]
    full = (m.pending[1] - 1, m.pending[2] - 5, m.pending[4], m.pending[3])
    assert full == (0, 0, 640, 480)
    # frame 0: the reset's exposure: reported, not tracked; the tracker still wants the whole image
    assert frame_of(app, 0, [(300, 200), (310, 200)], 1200, 1800, 1900) == []
    assert app.lib.shim_counters().frames_untracked == 1
    assert (m.pending[1] - 1, m.pending[2] - 5, m.pending[4], m.pending[3]) == full
    # frame 1: the full window; the robot's LEDs at x 300 and 310: the tracker initialises, asks for a window
    frame_of(app, 1, [(300, 200), (310, 200)], 2000, 3000, 3100)
    win_b = (m.pending[1] - 1, m.pending[2] - 5, m.pending[4], m.pending[3])
    assert win_b[2] == win_b[3] == 98 and win_b[0] % 2 == 0  # 2 roi_half + 1 = 97, aligned to 98 (MTV-5)
    # the IP filters nothing: the sensor's window changes two frames later than the IP's registers would
    assert app.ip.regs[regs.address("roi_start")] == 0 and app.ip.regs[regs.address("roi_end")] == 639 | 479 << 16
    # frame 2 was read with the full window still (B was written after frame 1 had ended): a window the
    # tracker asked for before its initialisation, stale (bt_track: BT_TRACK_STALE), so no pose from it
    assert frame_of(app, 2, [(300, 200), (310, 200)], 4000, 5000, 5100) == []
    # frame 3 was read with B: its regions are in B's coordinates
    poses = frame_of(app, 3, [(300 - win_b[0], 200 - win_b[1]), (310 - win_b[0], 200 - win_b[1])], 6000, 7000, 7100)
    assert len(poses) == 1 and pose_x_px(poses[0][1]) == pytest.approx(305, abs=0.01)
    untracked = app.lib.shim_counters().frames_untracked
    # a record lost (frame 5 follows frame 3): which window frame 5 had cannot be told
    assert frame_of(app, 5, [(10, 10), (20, 10)], 10000, 11000, 11100) == []
    assert app.lib.shim_counters().frames_untracked == untracked + 1
    # frame 6: its predecessor's record is there (5, last pixel 11000); the window written at 11100 is
    # younger than it: frame 6 used the one written at 7100
    frame_of(app, 6, [(300 - win_b[0], 200 - win_b[1]), (310 - win_b[0], 200 - win_b[1])], 12000, 13000, 13100)
    assert app.lib.shim_counters().frames_untracked == untracked + 1
    # frame 7: the previous frame ended at 13000, the window was written at 13100 + ... (after it) and the
    # one before at 11100: fine; now make a write land 100 clocks before a frame's end: ambiguous
    app.ip.regs[regs.address("cycle_counter")] = 14900
    assert app.console(b"set threshold 120") == ["threshold 120", "OK"]  # a configuration change writes the window
    frame_of(app, 7, [(1, 1), (11, 1)], 14000, 15000, 15100)
    frame_of(app, 8, [(1, 1), (11, 1)], 16000, 17000, 17100)
    assert app.lib.shim_counters().frames_untracked == untracked + 2
    assert m.violations == 0
