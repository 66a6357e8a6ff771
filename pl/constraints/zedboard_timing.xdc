# SPDX-License-Identifier: MIT
# ZedBoard timing constraints for Vivado (read after zedboard_pins.xdc by pl/vivado/build.tcl). The
# open flow cannot read them: nextpnr's XDC reader stops at get_pins and ignores set_max_delay and
# set_input_delay; it gets the core clock as --freq 100 instead (blobtrack.flows.bitstream).

# the core clock: FCLK0 of the PS7, 100 MHz (U-Boot's zynq-zed ps7_init sets FPGA0_CLK_CTRL
# 0x00100A00), defined on the PS7 pin as Xilinx's processing_system7 IP defines its clk_fpga_0
create_clock -name clk_fpga_0 -period 10.000 [get_pins u_ps7/FCLKCLK[0]]

# camera inputs: captured in IOB flip-flops (bt_zed_pl's input registers) on the rising edge of the
# receiver's clock. DS90CR288A at 85 MHz (TI SNLS056G, receiver switching characteristics): RxOUT
# setup to RxCLK OUT (RSRC) >= 3.5 ns, hold (RHRC) >= 3.5 ns, so the data change at most
# 11.764 - 3.5 = 8.264 ns and at least 3.5 ns after a rising clock edge (board traces matched).
set_property IOB TRUE [get_ports {cl_fval cl_lval cl_dval cl_data[*]}]
set_input_delay -clock cl_clk -max 8.264 [get_ports {cl_fval cl_lval cl_dval cl_data[*]}]
set_input_delay -clock cl_clk -min 3.500 [get_ports {cl_fval cl_lval cl_dval cl_data[*]}]

# the camera and core clocks are unrelated; the FIFO's Gray pointers and the reset cross with
# synchronisers (ASYNC_REG in the VHDL, which Vivado reads directly): their paths are bounded (one
# period of the faster clock, datapath only) instead of cut, so the pointer bits arrive within one
# sample of each other. No set_clock_groups: in Vivado it overrides set_max_delay between the same
# clocks.
set_max_delay -datapath_only 8.0 -from [get_clocks cl_clk] -to [get_clocks clk_fpga_0]
set_max_delay -datapath_only 8.0 -from [get_clocks clk_fpga_0] -to [get_clocks cl_clk]
# FCLK_RESET0_N comes from an SLCR register, not from a clock of this design: into the first stage of
# each reset synchroniser only
set_false_path -from [get_pins u_ps7/FCLKRESETN[0]]
