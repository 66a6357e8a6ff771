# SPDX-License-Identifier: MIT
"""The sensor drivers of ps_baremetal/lib (bt_sensor.c, bt_mt9v034.c, bt_mt9p031.c) and the register-level
sensor model of pl/sim/sensor (the twin's camera), built for the host and loaded with cffi, on a model I2C
bus whose transfers the tests can break."""
from __future__ import annotations

from functools import cache

from blobtrack.board.clib import shared_library
from blobtrack.workspace import ROOT
from cffi import FFI

LIB = ROOT / "ps_baremetal/lib"
MODEL = ROOT / "pl/sim/sensor"
SRC = [LIB / "source/bt_sensor.c", LIB / "source/bt_mt9v034.c", LIB / "source/bt_mt9p031.c",
       MODEL / "bt_sensor_model.c"]
HDRS = [LIB / "include/bt_sensor.h", LIB / "include/bt_i2c.h", MODEL / "bt_sensor_model.h"]

CDEF = """
typedef struct { void *ctx; int (*xfer)(void *ctx, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r,
                 size_t rlen); } bt_i2c_bus;
typedef struct { uint32_t x0, y0, w, h; } bt_sensor_window;
typedef struct bt_sensor bt_sensor;
typedef struct {
    const char *name; uint16_t chip_id; uint8_t addrs[4]; uint32_t full_w, full_h; uint32_t max_x0, max_y0;
    uint32_t pixclk_hz;
    uint32_t gain_min_milli, gain_max_milli; uint32_t shutter_max_rows; uint32_t window_latency, exposure_latency;
    void *start, *write_window, *write_shutter, *gain_code, *write_gain, *row_clocks, *frame_rows, *min_hblank;
    uint32_t min_vblank, default_vblank; uint32_t frame_extra_clocks;
} bt_sensor_ops;
struct bt_sensor {
    const bt_sensor_ops *ops; const bt_i2c_bus *bus; uint8_t addr; uint32_t extclk_hz, pixclk_hz; int started;
    bt_sensor_window window; uint32_t hblank, vblank; uint32_t hblank_want, vblank_want; uint32_t exposure_us;
    uint32_t shutter_rows; uint32_t gain_milli; uint16_t win_regs[6]; int win_regs_valid; int last_i2c;
    uint32_t i2c_errors;
};
extern bt_sensor_ops bt_mt9v034_ops;
extern bt_sensor_ops bt_mt9p031_ops;
int bt_sensor_probe(bt_sensor *s, const bt_i2c_bus *bus, uint32_t extclk_hz, uint32_t exposure_us, uint32_t gain_milli);
int bt_sensor_open(bt_sensor *s, const bt_sensor_ops *ops, const bt_i2c_bus *bus, uint8_t addr, uint32_t extclk_hz,
                   uint32_t exposure_us, uint32_t gain_milli);
int bt_sensor_set_window(bt_sensor *s, const bt_sensor_window *want, bt_sensor_window *got);
int bt_sensor_set_exposure(bt_sensor *s, uint32_t exposure_us);
int bt_sensor_set_gain(bt_sensor *s, uint32_t gain_milli);
int bt_sensor_set_blanking(bt_sensor *s, uint32_t hblank, uint32_t vblank);
double bt_sensor_row_time(const bt_sensor *s);
double bt_sensor_frame_time(const bt_sensor *s);
const char *bt_i2c_status_name(int status);
typedef struct { uint32_t m, n, p1; uint32_t pix_hz; } bt_sensor_pll;
int bt_mt9p031_pll(uint32_t extclk_hz, uint32_t pix_hz, bt_sensor_pll *pll);

"""

# the register-level sensor model (pl/sim/sensor/bt_sensor_model.h): one declaration for every test
MODEL_CDEF = """
typedef struct { uint32_t x0, y0, w, h; uint32_t row_clocks, frame_rows, frame_clocks, hblank_clocks;
                 uint32_t shutter_rows, gain_milli; int streaming, auto_exposure; uint32_t pixclk_hz; } bt_sm_frame;
typedef struct {
    int kind; uint8_t addr; uint32_t extclk_hz; uint16_t pending[256]; uint16_t live[256]; uint32_t shutter_next, shutter_live;
    uint32_t frames; uint32_t transactions, nacks, writes; uint32_t violations; uint8_t last_violation;
} bt_sensor_model;
void bt_sm_init(bt_sensor_model *m, int kind, uint8_t addr);
int bt_sm_xfer(bt_sensor_model *m, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen);
void bt_sm_frame_end(bt_sensor_model *m);
void bt_sm_readout(const bt_sensor_model *m, bt_sm_frame *f);
"""
CDEF += MODEL_CDEF


OK, BUS, ID, RANGE, STOPPED = 0, -1, -2, -3, -4
I2C_OK, NACK_ADDR, NACK_DATA, ARB_LOST, TIMEOUT = 0, -1, -2, -3, -4
MT9V034, MT9P031 = 0, 1


@cache
def lib():
    ffi = FFI()
    ffi.cdef(CDEF)
    return ffi, ffi.dlopen(str(shared_library("sensors", SRC, HDRS, [LIB / "include", MODEL])))


class Bus:
    """A model I2C bus: the sensor models on it answer their addresses; `fail` = (n, status) makes the
    n-th transfer from now fail with status (the device then sees nothing of it)."""

    def __init__(self, *models):
        self.ffi, self.lib = lib()
        self.models = list(models)
        self.log: list[tuple[int, bytes, int]] = []
        self.fail: tuple[int, int] | None = None
        self._cb = self.ffi.callback("int(void *, uint8_t, const uint8_t *, size_t, uint8_t *, size_t)", self._xfer)
        self.bus = self.ffi.new("bt_i2c_bus *", {"xfer": self._cb})

    def _xfer(self, _ctx, addr, w, wlen, r, rlen):
        data = bytes(self.ffi.buffer(w, wlen)) if wlen else b""
        self.log.append((addr, data, rlen))
        if self.fail is not None:
            n, status = self.fail
            if n == 0:
                self.fail = None
                return status
            self.fail = (n - 1, status)
        for m in self.models:
            if m.addr == addr:
                return 0 if self.lib.bt_sm_xfer(m, addr, w, wlen, r, rlen) == 0 else NACK_ADDR
        return NACK_ADDR


def model(kind: int, addr: int):
    ffi, l = lib()
    m = ffi.new("bt_sensor_model *")
    l.bt_sm_init(m, kind, addr)
    return m


def readout(m) -> dict:
    ffi, l = lib()
    f = ffi.new("bt_sm_frame *")
    l.bt_sm_readout(m, f)
    return {k: getattr(f, k) for k in ("x0", "y0", "w", "h", "row_clocks", "frame_rows", "frame_clocks",
                                       "hblank_clocks", "shutter_rows", "gain_milli", "streaming", "auto_exposure",
                                       "pixclk_hz")}
