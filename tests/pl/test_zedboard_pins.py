# SPDX-License-Identifier: MIT
"""bt_zed_top's pins and pl/constraints/zedboard_pins.xdc agree; CAN0 and I2C0 reach Pmod JA through EMIO;
zedboard_timing.xdc (Vivado) defines the core clock, the camera's input timing and the crossings."""
import re

from blobtrack.workspace import ROOT

TOP = (ROOT / "pl/rtl/top/bt_zed_top.vhd").read_text()
XDC = (ROOT / "pl/constraints/zedboard_pins.xdc").read_text()
TIMING = (ROOT / "pl/constraints/zedboard_timing.xdc").read_text()
# Pmod JA of the ZedBoard (bank 13, 3.3 V): pin number -> package pin
PMOD_JA = {1: "Y11", 2: "AA11", 3: "Y10", 4: "AA9", 7: "AB11", 8: "AB10", 9: "AB9", 10: "AA8"}


def top_ports() -> dict[str, str]:
    entity = TOP[TOP.index("entity bt_zed_top is"):TOP.index("end entity;")]
    ports = entity[entity.index("port ("):]
    out = {}
    for names, mode in re.findall(r"^\s*([\w, ]+?)\s*:\s*(in|out|inout)\s", ports, re.MULTILINE):
        for n in names.split(","):
            out[n.strip()] = mode
    return out


def constrained() -> dict[str, str]:
    pins = {}
    for pin, port in re.findall(r"PACKAGE_PIN\s+(\w+)[^}]*\}\s*\[get_ports\s+\{?(\w+(?:\[\d+\])?)\}?\]", XDC):
        assert port not in pins, f"{port} constrained twice"
        pins[port] = pin
    return pins


def test_every_pl_pin_is_constrained_and_nothing_else():
    pins = constrained()
    pl_ports = {p for p in top_ports() if not p.startswith(("DDR_", "FIXED_IO_"))}  # PS pins need no LOC
    bases = {re.sub(r"\[\d+\]$", "", p) for p in pins}
    assert pl_ports == bases, (pl_ports ^ bases)
    assert len(set(pins.values())) == len(pins), "two ports on one package pin"


def test_can_and_i2c_go_through_emio_to_pmod_ja():
    pins, ports = constrained(), top_ports()
    assert (ports["can_tx"], ports["can_rx"], ports["i2c_scl"], ports["i2c_sda"]) == ("out", "in", "inout", "inout")
    assert pins["can_tx"] == PMOD_JA[1] and pins["can_rx"] == PMOD_JA[2]
    assert pins["i2c_scl"] == PMOD_JA[7] and pins["i2c_sda"] == PMOD_JA[8]
    for sig in ("EMIOCAN0PHYTX => can_tx", "EMIOCAN0PHYRX => can_rx", "IO => i2c_scl", "IO => i2c_sda"):
        assert sig in TOP, sig
    assert re.search(r"PULLTYPE PULLUP\}\s*\[get_ports i2c_scl\]", XDC)


def test_every_clock_is_defined_and_the_crossings_are_bounded_both_ways():
    """The core clock (FCLK0 on the PS7 pin, 100 MHz) is defined, not only the camera's; the clock
    crossing is bounded by set_max_delay -datapath_only in both directions, and no set_clock_groups
    cuts those paths (in Vivado it would override them)."""
    assert re.search(r"create_clock -name clk_fpga_0 -period 10\.0+ \[get_pins u_ps7/FCLKCLK\[0\]\]", TIMING)
    assert re.search(r"create_clock -name cl_clk -period [\d.]+ \[get_ports cl_clk\]", XDC)
    assert "u_ps7 : PS7" in TOP and "FCLKCLK => fclk_v" in TOP
    lines = [ln for ln in (XDC + TIMING).splitlines() if not ln.lstrip().startswith("#")]
    assert not any("set_clock_groups" in ln for ln in lines)
    delays = [ln for ln in lines if ln.startswith("set_max_delay")]
    assert any("-datapath_only" in ln and "-from [get_clocks cl_clk] -to [get_clocks clk_fpga_0]" in ln for ln in delays)
    assert any("-datapath_only" in ln and "-from [get_clocks clk_fpga_0] -to [get_clocks cl_clk]" in ln for ln in delays)


def test_pulls_are_written_as_both_flows_read_them():
    """`PULLUP true` is ignored by nextpnr's XDC reader: PULLTYPE. CAN_RX is pulled up (recessive without a
    transceiver); the camera inputs are pulled down (no add-on board: no random FIFO pushes)."""
    lines = [ln for ln in XDC.splitlines() if not ln.lstrip().startswith("#")]
    assert not any(re.search(r"PULLUP\s+true", ln, re.IGNORECASE) for ln in lines)
    for port in ("i2c_scl", "i2c_sda", "can_rx"):
        assert any(f"[get_ports {port}]" in ln and "PULLTYPE PULLUP" in ln for ln in lines), port
    for port in ["cl_clk", "cl_fval", "cl_lval", "cl_dval"] + [f"cl_data[{i}]" for i in range(24)]:
        tgt = f"[get_ports {{{port}}}]" if "[" in port else f"[get_ports {port}]"
        assert any(ln.endswith(tgt) and "PULLTYPE PULLDOWN" in ln for ln in lines), port


def test_camera_inputs_have_io_registers_and_input_delays():
    """DS90CR288A at 85 MHz (TI SNLS056G): RSRC and RHRC >= 3.5 ns, so the data change between 3.5 ns and
    11.764 - 3.5 ns after the rising edge: set_input_delay -max 8.264 / -min 3.5, IOB registers."""
    lines = [ln for ln in TIMING.splitlines() if not ln.lstrip().startswith("#")]
    ports = "[get_ports {cl_fval cl_lval cl_dval cl_data[*]}]"
    assert f"set_property IOB TRUE {ports}" in lines
    assert f"set_input_delay -clock cl_clk -max 8.264 {ports}" in lines
    assert f"set_input_delay -clock cl_clk -min 3.500 {ports}" in lines
    period = float(re.search(r"create_clock -name cl_clk -period ([\d.]+)", XDC).group(1))
    assert abs(period - 3.5 - 8.264) < 1e-3


def test_the_vivado_script_reads_the_vhdl_and_both_constraint_files():
    """Vivado reads the VHDL itself (so ASYNC_REG on the synchronisers survives, unlike in GHDL's Verilog),
    in the order of pl/rtl/sources.txt, with the pins and the timing constraints; it refuses a bitstream
    with negative slack."""
    tcl = (ROOT / "pl/vivado/build.tcl").read_text()
    assert "read_vhdl -vhdl2008" in tcl and "sources.txt" in tcl and "pl sim" not in tcl
    assert "zedboard_pins.xdc" in tcl and "zedboard_timing.xdc" in tcl
    assert "synth_design -top bt_zed_top -part $part" in tcl and "set part xc7z020clg484-1" in tcl
    assert "get_timing_paths -delay_type max" in tcl and "get_timing_paths -delay_type min" in tcl and "exit 1" in tcl
    for f, signals in (("pl/rtl/video/bt_cdc_fifo.vhd", "rgray_w1, rgray_w2, wgray_r1, wgray_r2, lgray_r1, lgray_r2"),
                       ("pl/rtl/common/bt_reset_sync.vhd", "sync")):
        assert f"attribute ASYNC_REG of {signals} : signal is \"TRUE\";" in (ROOT / f).read_text(), f
