# SPDX-License-Identifier: MIT
"""The firmware's I2C driver (platform/zynq/cdns_i2c.c, built for the host) against the model of the
Cadence controller written from docs/hardware.md (cdns_i2c_model.py), and, end to end, the sensor driver
on it with the register-level sensor model as the device. Each test names the rows it checks."""
import pytest
from blobtrack.board.clib import shared_library
from blobtrack.workspace import ROOT
from cffi import FFI

from tests.camera.sensors import lib as sensor_lib
from tests.camera.sensors import model as sensor_model
from tests.firmware.cdns_i2c_model import ACK_EN, HOLD, MS, NEA, CdnsI2cModel
from tests.firmware.zynq_gpio_model import DIRM, OUTEN, ZynqGpioModel

SRC = [ROOT / "ps_baremetal/platform/zynq/cdns_i2c.c", ROOT / "ps_baremetal/platform/zynq/zynq_gpio.c"]
HDRS = [ROOT / "ps_baremetal/platform/zynq/cdns_i2c.h", ROOT / "ps_baremetal/lib/include/bt_i2c.h",
        ROOT / "ps_baremetal/platform/zynq/zynq_gpio.h"]
ffi = FFI()
ffi.cdef("""
typedef struct {
    uint32_t (*rd)(void *ctx, uint32_t off); void (*wr)(void *ctx, uint32_t off, uint32_t v);
    uint64_t (*now_us)(void *ctx);
    void (*scl)(void *ctx, int level); int (*sda)(void *ctx); void (*set_sda)(void *ctx, int level);
    void (*delay_us)(void *ctx, uint32_t us);
    void *ctx; void *pin_ctx; uint32_t ref_hz; uint32_t scl_hz; uint32_t div_a, div_b;
    uint32_t transfers, nacks, arbitration_lost, timeouts, recoveries, recovery_failures;
} cdns_i2c_dev;
uint32_t cdns_i2c_divisors(uint32_t ref_hz, uint32_t scl_hz, uint32_t *div_a, uint32_t *div_b);
int cdns_i2c_init(cdns_i2c_dev *d, uint32_t scl_hz);
int cdns_i2c_xfer(void *dev, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen);
int cdns_i2c_recover(cdns_i2c_dev *d);
typedef struct {
    uint32_t (*rd)(void *ctx, uint32_t off); void (*wr)(void *ctx, uint32_t off, uint32_t v); void *ctx;
    void (*delay_us)(void *ctx, uint32_t us); unsigned scl, sda;
} zynq_gpio_pins;
void zynq_gpio_i2c_scl(void *pins, int level);
int zynq_gpio_i2c_sda(void *pins);
void zynq_gpio_i2c_set_sda(void *pins, int level);
void zynq_gpio_i2c_delay(void *pins, uint32_t us);
""")
LIB = ffi.dlopen(str(shared_library("cdns_i2c", SRC, HDRS, [ROOT / "ps_baremetal/lib/include"])))
OK, NACK_ADDR, NACK_DATA, ARB_LOST, TIMEOUT, BUSY, ARG = 0, -1, -2, -3, -4, -5, -6
CPU_1X_ZED = 666_666_666 // 6  # I2C-1: CPU_1x of the ZedBoard after U-Boot (6:2:1 of 666.67 MHz)


class Dev:
    """A cdns_i2c_dev on the model's registers; its clock is the model's, 1 us further per reading."""

    def __init__(self, model: CdnsI2cModel, recovery: bool = True):
        self.m = model
        cb = ffi.callback
        self._cbs = [cb("uint32_t(void *, uint32_t)", lambda _c, off: model.read(off)),
                     cb("void(void *, uint32_t, uint32_t)", lambda _c, off, v: model.write(off, v)),
                     cb("uint64_t(void *)", self._tick),
                     cb("void(void *, int)", lambda _c, lv: model.set_scl(lv)),
                     cb("int(void *)", lambda _c: model.sda()),
                     cb("void(void *, int)", lambda _c, lv: model.set_sda(lv)),
                     cb("void(void *, uint32_t)", lambda _c, us: model.advance(us))]
        fields = {"rd": self._cbs[0], "wr": self._cbs[1], "now_us": self._cbs[2], "ref_hz": model.ref_hz}
        if recovery:
            fields |= {"scl": self._cbs[3], "sda": self._cbs[4], "set_sda": self._cbs[5], "delay_us": self._cbs[6]}
        self.d = ffi.new("cdns_i2c_dev *", fields)

    def _tick(self, _ctx):
        self.m.advance(1)
        return int(self.m.now_us)

    def xfer(self, addr, w=b"", rlen=0):
        wb = ffi.new("uint8_t[]", w or b"\0")
        rb = ffi.new("uint8_t[]", max(rlen, 1))
        st = LIB.cdns_i2c_xfer(self.d, addr, wb, len(w), rb, rlen)
        return st, bytes(rb)[:rlen]


def oracle_divisors(ref, scl):
    """I2C-2 as Linux cdns_i2c_calc_divs describes it: every div_a 0..3 with div_b rounded up, the largest
    rate not above scl (first best kept)."""
    best = None
    if not 1 <= ref // (22 * scl) <= 256:
        return None
    for a in range(4):
        b = -(-ref // (22 * scl * (a + 1)))
        if not 1 <= b <= 64:
            continue
        got = ref // (22 * (a + 1) * b)
        if got <= scl and (best is None or scl - got < scl - best[2]):
            best = (a, b - 1, got)
    return best


@pytest.mark.parametrize("ref", [CPU_1X_ZED, 111_111_111, 50_000_000, 133_333_333, 1_000_000])
@pytest.mark.parametrize("scl", [100_000, 400_000, 10_000])
def test_divisors_are_linuxs(ref, scl):
    a, b = ffi.new("uint32_t *"), ffi.new("uint32_t *")
    got = LIB.cdns_i2c_divisors(ref, scl, a, b)
    want = oracle_divisors(ref, scl)
    assert (got == 0) if want is None else ((a[0], b[0], got) == want)


def test_zedboard_rates():
    """I2C-1/I2C-2: on CPU_1x = 111.1 MHz, 400 kHz is 388.5 kHz (div_a 0, div_b 12) and 100 kHz 99.03 kHz
    (div_a 0, div_b 50)."""
    m = CdnsI2cModel(ref_hz=CPU_1X_ZED)
    dev = Dev(m)
    assert LIB.cdns_i2c_init(dev.d, 400_000) == 0
    assert (dev.d.div_a, dev.d.div_b, dev.d.scl_hz) == (0, 12, 388_500)
    assert m.cr & (MS | NEA | ACK_EN) == MS | NEA | ACK_EN and not m.cr & HOLD
    assert round(m.scl_hz()) == 388_500 and m.timeout_reg == 0xFF and m.imr == 0x2FF
    assert LIB.cdns_i2c_init(dev.d, 100_000) == 0 and (dev.d.div_a, dev.d.div_b, dev.d.scl_hz) == (0, 50, 99_029)
    assert LIB.cdns_i2c_init(dev.d, 5_000) == -1  # below the slowest SCL the dividers give


def ready(recovery=True, ref=CPU_1X_ZED, rate=400_000):
    m = CdnsI2cModel(ref_hz=ref)
    dev = Dev(m, recovery)
    assert LIB.cdns_i2c_init(dev.d, rate) == 0
    return m, dev


def test_a_write_reaches_the_device_at_the_scl_rate():
    """I2C-4/I2C-6: the FIFO's bytes after the address, one transaction, a stop."""
    m, dev = ready()
    seen = []
    m.devices[0x48] = lambda w, n: seen.append((w, n)) or b""
    t0 = m.now_us
    assert dev.xfer(0x48, bytes(range(13)))[0] == OK
    assert seen == [(bytes(range(13)), 0)] and m.stops == 1 and m.starts == 1
    assert m.now_us - t0 >= 14 * 9 / 388_500 * 1e6  # address and 13 bytes at 388.5 kHz


def test_a_write_then_read_is_one_transaction_with_a_repeated_start():
    """I2C-5/I2C-6 (HOLD kept between the messages, released before the last address)."""
    m, dev = ready()
    m.devices[0x48] = lambda w, n: bytes([0x13, 0x24, 0, 0][:n]) if w == b"\x00" else b"\xff" * n
    st, data = dev.xfer(0x48, b"\x00", 2)
    assert st == OK and data == b"\x13\x24"
    assert m.log == [("xfer", 0x48, b"\x00", 2)] and m.repeated_starts == 1 and m.stops == 1
    st, data = dev.xfer(0x48, b"", 3)  # a read alone
    assert st == OK and data == b"\xff\xff\xff" and m.starts == 2


def test_a_missing_device_is_an_address_nack_and_the_bus_is_free_after_it():
    """I2C-7 (NACK), I2C-3 (Linux cdns_i2c_master_reset after an error)."""
    m, dev = ready()
    m.devices[0x48] = lambda w, n: b"\x00" * n
    assert dev.xfer(0x49, b"\x01\x02")[0] == NACK_ADDR
    assert dev.xfer(0x49, b"\x00", 2)[0] == NACK_ADDR and dev.d.nacks == 2
    m.advance(5)  # the stop the released hold lets out
    assert not m.kept and not m.active and not m.cr & HOLD and m.xfer == 0
    assert dev.xfer(0x48, b"\x00", 2) == (OK, b"\x00\x00")


def test_a_refused_byte_is_a_data_nack():
    m, dev = ready()
    m.devices[0x48] = lambda w, n: b""
    m.nack_data_at[0x48] = 2
    assert dev.xfer(0x48, b"\x01\x02\x03\x04")[0] == NACK_DATA


def test_lost_arbitration_is_reported_and_the_next_transfer_works():
    """I2C-7: ISR.ARB_LOST."""
    m, dev = ready()
    m.devices[0x48] = lambda w, n: b"\x55" * n
    m.lose_arbitration = True
    assert dev.xfer(0x48, b"\x00", 2)[0] == ARB_LOST and dev.d.arbitration_lost == 1
    assert dev.xfer(0x48, b"\x00", 2) == (OK, b"\x55\x55")


def test_a_device_that_never_lets_go_times_out_in_bounded_time():
    """Every wait bounded: a transfer stuck (SCL held by the device) ends with a timeout after about four
    times its bytes' time plus 2 ms, the controller reset."""
    m, dev = ready()
    m.devices[0x48] = lambda w, n: b""
    m.stretch_forever = True
    t0 = m.now_us
    assert dev.xfer(0x48, b"\x01\x02\x03")[0] == TIMEOUT and dev.d.timeouts == 1
    assert m.now_us - t0 < 5 * 9 * 4 / 388_500 * 1e6 + 2000 + 200
    m.stretch_forever = False
    assert dev.xfer(0x48, b"\x01")[0] == OK


@pytest.mark.parametrize("held", [1, 5, 9])
def test_a_device_holding_sda_is_clocked_free(held):
    """I2C-8/I2C-9: SR.BA while SDA is held low; up to nine SCL clocks free it, then a stop; the transfer
    goes on."""
    m, dev = ready()
    m.devices[0x48] = lambda w, n: b"\x07" * n
    m.sda_held_clocks = held
    assert dev.xfer(0x48, b"\x00", 1) == (OK, b"\x07")
    assert m.scl_pulses >= held and dev.d.recoveries == 1 and m.sda() == 1


def test_a_bus_held_for_good_or_without_recovery_pins_is_busy():
    m, dev = ready()
    m.devices[0x48] = lambda w, n: b""
    m.sda_held_clocks = 1000
    assert dev.xfer(0x48, b"\x00")[0] == BUSY and dev.d.recovery_failures == 1
    m2, dev2 = ready(recovery=False)
    m2.devices[0x48] = lambda w, n: b""
    m2.sda_held_clocks = 1
    assert dev2.xfer(0x48, b"\x00")[0] == BUSY


def test_transfers_the_controller_cannot_carry_are_refused():
    m, dev = ready()
    assert dev.xfer(0x48, b"")[0] == ARG and dev.xfer(0x48, bytes(17))[0] == ARG and dev.xfer(0x80, b"\x00")[0] == ARG
    assert m.starts == 0


def test_the_sensor_driver_over_the_controller():
    """End to end: bt_sensor_probe over cdns_i2c over the controller model, the sensor model behind it."""
    sffi, sl = sensor_lib()
    m, dev = ready()
    sm = sensor_model(0, 0x4C)

    def device(w, n):
        wb = sffi.new("uint8_t[]", w or b"\0")
        rb = sffi.new("uint8_t[]", max(n, 1))
        assert sl.bt_sm_xfer(sm, 0x4C, wb, len(w), rb, n) == 0
        return bytes(rb)[:n]

    m.devices[0x4C] = device
    xfer = sffi.cast("int(*)(void *, uint8_t, const uint8_t *, size_t, uint8_t *, size_t)",
                     ffi.cast("uintptr_t", ffi.addressof(LIB, "cdns_i2c_xfer")))
    bus = sffi.new("bt_i2c_bus *", {"ctx": sffi.cast("void *", ffi.cast("uintptr_t", dev.d)), "xfer": xfer})
    s = sffi.new("bt_sensor *")
    assert sl.bt_sensor_probe(s, bus, 0, 2000, 2000) == 0
    win = sffi.new("bt_sensor_window *", {"x0": 100, "y0": 40, "w": 97, "h": 97})
    assert sl.bt_sensor_set_window(s, win, sffi.NULL) == 0
    assert [sm.pending[r] for r in range(1, 5)] == [101, 45, 98, 98] and sm.pending[0x35] == 32
    assert sm.violations == 0 and m.repeated_starts >= 1  # the chip-id read: write, repeated start, read


def test_recovery_through_the_zedboards_emio_gpio_pins():
    """ZedBoard wiring (bt_zed_top, docs/camera.md): the recovery clocks SCL through EMIO GPIO 0 and reads SDA
    on GPIO 1 (zynq_gpio.c against the GPIO model of docs/hardware.md GPIO-1..3); afterwards both pins are
    released (output disabled) and the transfer goes on."""
    m = CdnsI2cModel(ref_hz=CPU_1X_ZED)
    gpio = ZynqGpioModel(m)
    keep = [ffi.callback("uint32_t(void *, uint32_t)", lambda _c, off: gpio.read(off)),
            ffi.callback("void(void *, uint32_t, uint32_t)", lambda _c, off, v: gpio.write(off, v)),
            ffi.callback("void(void *, uint32_t)", lambda _c, us: m.advance(us))]
    pins = ffi.new("zynq_gpio_pins *", {"rd": keep[0], "wr": keep[1], "delay_us": keep[2], "scl": 0, "sda": 1})
    dev = Dev(m, recovery=False)
    dev.d.scl = ffi.cast("void (*)(void *, int)", ffi.addressof(LIB, "zynq_gpio_i2c_scl"))
    dev.d.sda = ffi.cast("int (*)(void *)", ffi.addressof(LIB, "zynq_gpio_i2c_sda"))
    dev.d.set_sda = ffi.cast("void (*)(void *, int)", ffi.addressof(LIB, "zynq_gpio_i2c_set_sda"))
    dev.d.delay_us = ffi.cast("void (*)(void *, uint32_t)", ffi.addressof(LIB, "zynq_gpio_i2c_delay"))
    dev.d.pin_ctx = pins
    assert LIB.cdns_i2c_init(dev.d, 400_000) == 0
    m.devices[0x48] = lambda w, n: b"\x24" * n
    m.sda_held_clocks = 6
    assert dev.xfer(0x48, b"\x00", 1) == (OK, b"\x24")
    assert m.scl_pulses >= 6 and dev.d.recoveries == 1
    assert gpio.regs[OUTEN] & 0b11 == 0 and gpio.regs[DIRM] & 0b11  # both released, both were outputs
