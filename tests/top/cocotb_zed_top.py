# SPDX-License-Identifier: MIT
"""cocotb tests of bt_zed_top itself, with the PS7 replaced by its bus-functional model (pl/sim/ps7/ and
tests/top/ps7_bfm.py): what the top wires between the PS7 and bt_zed_pl, and between the PS7 and the
pads (run by test_zed_top.py)."""
import cocotb
from blobtrack import regs
from cocotb.triggers import ClockCycles, Timer, with_timeout
from cocotbext.axi.constants import AxiResp

from tests.top.ps7_bfm import I2cEmio, Ps7Bfm

BASE = 0x43C0_0000
A = {name: BASE + r["address"] for name, r in regs.REGISTERS.items()}
CTRL = regs.REGISTERS["control"]["fields"]


async def start(dut) -> Ps7Bfm:
    ps = Ps7Bfm(dut, dut.fclk, dut.fclk_resetn, "m_axi", aclk=dut.aclk)
    for s in (dut.cl_clk, dut.cl_fval, dut.cl_lval, dut.cl_dval, dut.dev_scl_low, dut.dev_sda_low, dut.can_tx_ps):
        s.value = 0
    dut.cl_data.value = 0
    dut.gpio_o.value, dut.gpio_tn.value = 0, 0  # EMIO GPIO outputs disabled, as after reset
    dut.can_rx.value = 1
    await ps.release_reset(8)
    await ClockCycles(dut.aclk, 12)
    return ps


@cocotb.test()
async def ps7_bursts_reach_the_ip_with_ids_and_rlast(dut):
    """A 16-beat read through the PS7's port returns 16 beats, RLAST on the 16th (cocotbext-axi's master
    counts them), each the register at its address; a write burst writes each beat; IDs come back."""
    ps = await start(dut)
    assert await ps.read32(A["id"]) == 0x424C4F42
    single = [await ps.read32(BASE + 4 * i) for i in range(16)]
    got = await with_timeout(ps.axi.read(BASE, 64, arid=0xABC), 20, "us")
    assert got.resp == AxiResp.OKAY
    words = [int.from_bytes(got.data[4 * i:4 * i + 4], "little") for i in range(16)]
    skip = {(A["cycle_counter"] - BASE) // 4}
    assert [w for i, w in enumerate(words) if i not in skip] == [w for i, w in enumerate(single) if i not in skip]
    res = await with_timeout(ps.axi.write(A["threshold"], bytes([0x21, 0, 0, 0, 1, 0, 0, 0]), awid=0x5A5),
                             20, "us")
    assert res.resp == AxiResp.OKAY
    assert [await ps.read32(A["threshold"]), await ps.read32(A["weight_mode"])] == [0x21, 1]


@cocotb.test()
async def i2c_pads_follow_the_emio_tristate_polarity(dut):
    """EMIOI2C0SCLTN/SDATN are active low (processing_system7 wrapper: T = ~T_n): TN = 0 releases the line
    (the pull-up makes it high), TN = 1 with O = 0 pulls it low; a device pulling low is read back."""
    await start(dut)
    scl, sda = I2cEmio(dut.scl_o, dut.scl_tn), I2cEmio(dut.sda_o, dut.sda_tn)
    await Timer(20, unit="ns")
    assert (int(dut.scl_pad.value), int(dut.sda_pad.value)) == (1, 1), "a released line must float high"
    assert (int(dut.scl_i.value), int(dut.sda_i.value)) == (1, 1)
    scl.drive_low()
    await Timer(20, unit="ns")
    assert (int(dut.scl_pad.value), int(dut.sda_pad.value)) == (0, 1)
    assert int(dut.scl_i.value) == 0
    scl.release()
    sda.drive_low()
    await Timer(20, unit="ns")
    assert (int(dut.scl_pad.value), int(dut.sda_pad.value)) == (1, 0)
    sda.release()
    dut.dev_scl_low.value = 1  # clock stretching by the device
    await Timer(20, unit="ns")
    assert int(dut.scl_pad.value) == 0 and int(dut.scl_i.value) == 0
    dut.dev_scl_low.value = 0
    dut.can_tx_ps.value = 1
    dut.can_rx.value = 0
    await Timer(20, unit="ns")
    assert int(dut.can_tx.value) == 1 and int(dut.can_rx_ps.value) == 0  # CAN0 through EMIO, straight


@cocotb.test()
async def interrupt_lines_reach_irq_f2p_0_and_1(dut):
    """The built-in test pattern makes frames: frame-done on IRQ_F2P[1] (GIC 62), results on IRQ_F2P[0]
    (GIC 61), both gone once acknowledged and popped."""
    ps = await start(dut)
    en = 1 << CTRL["enable"][0] | 1 << CTRL["irq_region_enable"][0] | 1 << CTRL["irq_frame_enable"][0]
    await ps.write32(A["control"], en | 1 << CTRL["test_pattern"][0])
    for _ in range(200):
        if int(dut.irq.value) & 2:
            break
        await ClockCycles(dut.aclk, 50)
    assert int(dut.irq.value) & 0b11 == 0b11, f"IRQ_F2P = {int(dut.irq.value):#x}"
    await ps.write32(A["control"], en)  # stop the pattern, then drain
    await ps.write32(A["irq_status"], 0b10)
    for _ in range(64):
        if regs.field(await ps.read32(A["result_kind"]), "result_kind", "kind") == regs.RESULT_KIND_NONE:
            break
        await ps.write32(A["command"], 2)
    await ps.write32(A["irq_status"], 0b10)
    await ClockCycles(dut.aclk, 4)
    assert int(dut.irq.value) & 0b01 == 0


@cocotb.test()
async def gpio_0_and_1_pull_the_i2c_lines_for_bus_recovery(dut):
    """docs/camera.md: EMIO GPIO 0/1 enabled as outputs driving 0 pull SCL/SDA low beside the controller
    (open-drain wired AND); disabled (EMIOGPIOTN 0, the reset state) they leave the lines alone; both pads
    are read back on EMIO GPIO 0/1 (a device holding SDA low is seen there)."""
    await start(dut)
    I2cEmio(dut.scl_o, dut.scl_tn), I2cEmio(dut.sda_o, dut.sda_tn)  # the controller releases both
    dut.gpio_o.value, dut.gpio_tn.value = 0, 0
    await Timer(20, unit="ns")
    assert (int(dut.scl_pad.value), int(dut.sda_pad.value)) == (1, 1) and int(dut.gpio_i.value) == 0b11
    dut.gpio_tn.value = 0b01  # GPIO 0 output, driving 0
    await Timer(20, unit="ns")
    assert (int(dut.scl_pad.value), int(dut.sda_pad.value)) == (0, 1) and int(dut.scl_i.value) == 0
    assert int(dut.gpio_i.value) == 0b10
    dut.gpio_o.value = 0b01  # GPIO 0 output, driving 1: released (open drain)
    await Timer(20, unit="ns")
    assert int(dut.scl_pad.value) == 1
    dut.gpio_tn.value, dut.gpio_o.value = 0b10, 0b00  # GPIO 1 pulls SDA
    await Timer(20, unit="ns")
    assert (int(dut.scl_pad.value), int(dut.sda_pad.value)) == (1, 0) and int(dut.sda_i.value) == 0
    dut.gpio_tn.value = 0
    dut.dev_sda_low.value = 1  # a device holds SDA: GPIO 1 reads it
    await Timer(20, unit="ns")
    assert int(dut.gpio_i.value) == 0b01
    dut.dev_sda_low.value = 0
