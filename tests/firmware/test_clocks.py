# SPDX-License-Identifier: MIT
"""The firmware's clock arithmetic (platform/zynq/zynq_clk.c and xcan_bit_timing, built for the host)
against the clock-tree model of docs/hardware.md (slcr_model.py) and against python-can's BitTiming,
an oracle we did not write: UART divisors from the UART clock the SLCR reports (ZedBoard: 50 MHz, QEMU:
13.76 MHz), the CAN reference clock the firmware sets from the IO PLL, and exact CAN bit timings with a
sample point of 75 to 87.5 % and SJW >= 2 at every standard rate on several reference clocks."""
import can
import pytest
from blobtrack.board.clib import shared_library
from blobtrack.workspace import ROOT
from cffi import FFI

from tests.firmware import slcr_model as slcr

Z = ROOT / "ps_baremetal/platform/zynq"
ffi = FFI()
ffi.cdef("""
typedef struct { uint32_t arm_pll, ddr_pll, io_pll; uint32_t ps_clk_hz; } zynq_plls;
uint32_t zynq_pll_hz(uint32_t pll_ctrl, uint32_t ps_clk_hz);
uint32_t zynq_clk_ref_hz(const zynq_plls *p, uint32_t clk_ctrl, int two_dividers);
typedef struct { uint32_t cd, bdiv, baud; } zynq_uart_div;
uint32_t zynq_uart_divisors(uint32_t ref_hz, uint32_t baud, zynq_uart_div *out);
uint32_t zynq_can_clk_ctrl(uint32_t io_pll_hz);
uint32_t zynq_cpu_1x_hz(const zynq_plls *p, uint32_t arm_clk_ctrl, uint32_t clk_621_true);
typedef struct { uint32_t brp, tseg1, tseg2, sjw, bitrate, sample_permille; } xcan_timing;
int xcan_bit_timing(uint32_t ref_hz, uint32_t bitrate, xcan_timing *t);
""")
LIB = ffi.dlopen(str(shared_library("zynqclk", [Z / "zynq_clk.c", Z / "xcan.c"],
                                    [Z / "zynq_clk.h", Z / "xcan.h", ROOT / "ps_baremetal/lib/include/bt_can_proto.h"],
                                    [Z, ROOT / "ps_baremetal/lib/include"])))
RATES = [1_000_000, 500_000, 250_000, 125_000]


def plls(regs):
    return ffi.new("zynq_plls *", {"arm_pll": regs["arm_pll"], "ddr_pll": regs["ddr_pll"], "io_pll": regs["io_pll"],
                                   "ps_clk_hz": slcr.PS_CLK})


@pytest.mark.parametrize("regs,ctrl,want_mhz", [(slcr.ZEDBOARD, 0x1402, 50.0), (slcr.QEMU_RESET, 0x3F03, 13.757),
                                                (slcr.ZEDBOARD, 0x00100A00, 100.0), (slcr.ZEDBOARD, 0x0A21, 100.0)])
def test_reference_clocks_match_the_clock_tree(regs, ctrl, want_mhz):
    """CLK-2, CLK-3, CLK-4, CLK-5 (0x0A21: SRCSEL 2, the ARM PLL / 10 -> 133 MHz: checked against the model)"""
    two = ctrl == 0x00100A00
    got = LIB.zynq_clk_ref_hz(plls(regs), ctrl, two)
    assert got == slcr.ref_hz(regs, ctrl, two)
    if ctrl != 0x0A21:
        assert abs(got / 1e6 - want_mhz) < 0.001
    assert LIB.zynq_pll_hz(0x0001A018, slcr.PS_CLK) == slcr.PS_CLK  # PLL_BYPASS_FORCE


@pytest.mark.parametrize("ref", [50_000_000, 13_756_613, 100_000_000, 33_333_333, 25_000_000, 1_843_200])
@pytest.mark.parametrize("baud", [115200, 9600, 921600, 57600])
def test_uart_divisors_are_the_linux_drivers(ref, baud):
    """UART-1"""
    d = ffi.new("zynq_uart_div *")
    got = LIB.zynq_uart_divisors(ref, baud, d)
    want = slcr.uart_divisors(ref, baud)
    if want is None:  # 921600 from 1.8432 MHz: CD would be below 1
        assert got == 0
        return
    assert (d.cd, d.bdiv, got) == want
    assert got == ref // (d.cd * (d.bdiv + 1))


def test_console_at_115200_on_the_zedboard_and_in_qemu():
    """UART-1, CLK-4, CLK-5: the old firmware's fixed 100 MHz reference would give 57,600 baud on the
    ZedBoard's 50 MHz; computed from the SLCR both come out within 0.4 % of 115200."""
    for regs in (slcr.ZEDBOARD, slcr.QEMU_RESET):
        ref = slcr.ref_hz(regs, regs["uart_clk"])
        d = ffi.new("zynq_uart_div *")
        assert abs(LIB.zynq_uart_divisors(ref, 115200, d) - 115200) / 115200 < 0.004
    wrong_cd = round(100e6 / (115200 * 7))  # what a 100 MHz assumption programs
    assert abs(50e6 / (wrong_cd * 7) - 57600) < 100


@pytest.mark.parametrize("f_clock", [40_000_000, 39_999_999, 20_000_000, 24_000_000, 80_000_000, 16_000_000,
                                     8_000_000, 100_000_000])
@pytest.mark.parametrize("bitrate", RATES)
def test_bit_timing_against_python_can(f_clock, bitrate):
    """CAN-2, CAN-13: python-can computes the bit rate and sample point of the registers' values."""
    t = ffi.new("xcan_timing *")
    if LIB.xcan_bit_timing(f_clock, bitrate, t) != 0:
        # none exists: python-can cannot find an exact one either
        with pytest.raises(ValueError):
            can.BitTiming.from_sample_point(f_clock=f_clock, bitrate=bitrate, sample_point=80.0)
        assert f_clock < 8 * bitrate or f_clock % bitrate
        return
    bt = can.BitTiming(f_clock=f_clock, brp=t.brp, tseg1=t.tseg1, tseg2=t.tseg2, sjw=t.sjw)
    exact = f_clock / (t.brp * bt.nbt)
    assert abs(exact - bitrate) / bitrate <= 100e-6
    assert bt.bitrate == round(exact) and 75.0 <= bt.sample_point <= 87.5 and bt.sjw >= 2
    assert 8 <= bt.nbt <= 25 and 1 <= t.tseg1 <= 16 and 2 <= t.tseg2 <= 8 and t.sjw <= min(4, t.tseg2)
    assert abs(t.sample_permille / 10 - bt.sample_point) < 0.1
    nominal = 75.0 if bitrate > 800_000 else 80.0 if bitrate > 500_000 else 87.5
    ours = abs(bt.sample_point - nominal)
    for sp in (75.0, 80.0, 87.5):  # python-can's own search does no better at the nominal point
        try:
            theirs = can.BitTiming.from_sample_point(f_clock=f_clock, bitrate=bitrate, sample_point=sp)
        except ValueError:
            continue
        if sp == nominal and theirs.tseg2 >= 2:  # SJW >= 2 needs TSEG2 >= 2; python-can may pick TSEG2 1
            assert ours <= abs(theirs.sample_point - nominal) + 1e-9


def test_the_zc702_clock_is_refused_at_1_mbit():
    """The earlier 23.81 MHz reference (IO PLL / 14 / 3): 12 quanta give 992,063 bit/s, 0.79 % slow;
    no timing within 100 ppm exists, and python-can finds none either."""
    t = ffi.new("xcan_timing *")
    assert LIB.xcan_bit_timing(1_000_000_000 // 42, 1_000_000, t) != 0
    with pytest.raises(ValueError):
        can.BitTiming.from_sample_point(f_clock=1_000_000_000 // 42, bitrate=1_000_000, sample_point=75.0)


@pytest.mark.parametrize("regs", [slcr.ZEDBOARD])
def test_the_can_clock_the_firmware_sets_on_the_zedboard(regs):
    """CLK-3, CLK-4: from the 1000 MHz IO PLL the firmware picks IO PLL / 25 = 40 MHz (two dividers),
    and every standard rate then has an exact timing (python-can agrees)."""
    io = slcr.pll_hz(regs["io_pll"])
    ctrl = LIB.zynq_can_clk_ctrl(io)
    assert ctrl & 1 and ctrl >> 4 & 3 == 0  # CAN0 clock on, IO PLL
    ref = slcr.ref_hz(regs, ctrl, two_dividers=True)
    assert abs(ref - 40e6) < 10
    for rate in RATES:
        t = ffi.new("xcan_timing *")
        assert LIB.xcan_bit_timing(ref, rate, t) == 0
        bt = can.BitTiming(f_clock=ref, brp=t.brp, tseg1=t.tseg1, tseg2=t.tseg2, sjw=t.sjw)
        assert abs(ref / (t.brp * bt.nbt) - rate) / rate < 1e-6


def test_no_can_clock_from_qemus_io_pll():
    """CLK-5: 866.7 MHz (FDIV 26) divides to no clock with an exact 1 Mbit/s: the firmware says so."""
    assert LIB.zynq_can_clk_ctrl(slcr.pll_hz(slcr.QEMU_RESET["io_pll"])) == 0


def test_global_timer_rate_from_the_clock_tree():
    """CLK-7: 333.3 MHz on the ZedBoard (ARM PLL 1333 MHz / 2 / 2)."""
    assert abs(slcr.cpu_3x2x_hz(slcr.ZEDBOARD) - 333.33e6) < 1e4


@pytest.mark.parametrize("regs", [slcr.ZEDBOARD, slcr.QEMU_RESET, {**slcr.ZEDBOARD, "clk_621": 0},
                                  {**slcr.ZEDBOARD, "arm_clk": 0x1F000320}])
def test_cpu_1x_the_i2c_controllers_clock(regs):
    """CLK-8, I2C-1: the clock of the I2C controller; 111.1 MHz on the ZedBoard (666.7 MHz in 6:2:1)."""
    got = LIB.zynq_cpu_1x_hz(plls(regs), regs["arm_clk"], regs.get("clk_621", 1))
    assert got == slcr.cpu_1x_hz(regs)
    if regs is slcr.ZEDBOARD:
        assert abs(got - 111.11e6) < 1e4
