# SPDX-License-Identifier: MIT
# ZedBoard (XC7Z020-1CLG484) pins of the fabric, read by both flows: Vivado, and upstream nextpnr's
# himbaechel/xilinx XDC reader, which takes only `set_property` on `[get_ports NAME]` (one port a
# command) and `create_clock -period` on `[get_ports NAME]` (blobtrack.flows.bitstream checks that this
# file holds nothing else). Timing constraints for Vivado: zedboard_timing.xdc. The PS7's own pins
# (DDR, MIO, PS_CLK/PORB/SRSTB) are dedicated and need no constraint.
# Pull resistors are PULLTYPE (both tools read it; nextpnr ignores `PULLUP true`).

# CameraLink base input: a DS90CR288A-class channel-link receiver on an FMC LPC add-on board.
# THIS PINOUT IS THE ONE PART A USER ADAPTS: it follows one add-on's wiring of the receiver's
# parallel outputs to FMC LA pairs, single-ended. The DS90CR288A is a 3.3 V part (its outputs swing to
# its 3.3 V supply, TI SNLS056G), so the FMC bank runs at VADJ = 3.3 V (ZedBoard jumper J18 on 3V3) and
# the camera lines are LVCMOS33; an add-on with level translators to 2.5 V needs VADJ 2.5 V and
# LVCMOS25 on every camera line instead (a 3.3 V output into a 2.5 V bank exceeds its input limit).
# Check your board's schematic and edit the PACKAGE_PIN lines; keep the clock on a clock-capable (_CC)
# pin. Without the add-on board the camera inputs would float: each is pulled low (no frame valid, no
# FIFO pushes).

# receiver clock output (RxCLK OUT) -> FMC LA00_CC_P, 85 MHz
set_property -dict {PACKAGE_PIN M19 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports cl_clk]
create_clock -name cl_clk -period 11.764 [get_ports cl_clk]

# control bits: FVAL, LVAL, DVAL
set_property -dict {PACKAGE_PIN N19 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports cl_fval]
set_property -dict {PACKAGE_PIN N20 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports cl_lval]
set_property -dict {PACKAGE_PIN P17 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports cl_dval]

# 24 data bits, ports A (7:0), B (15:8), C (23:16) of CameraLink base
set_property -dict {PACKAGE_PIN P18 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[0]}]
set_property -dict {PACKAGE_PIN N22 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[1]}]
set_property -dict {PACKAGE_PIN P22 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[2]}]
set_property -dict {PACKAGE_PIN M21 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[3]}]
set_property -dict {PACKAGE_PIN M22 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[4]}]
set_property -dict {PACKAGE_PIN J18 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[5]}]
set_property -dict {PACKAGE_PIN K18 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[6]}]
set_property -dict {PACKAGE_PIN L21 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[7]}]
set_property -dict {PACKAGE_PIN L22 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[8]}]
set_property -dict {PACKAGE_PIN T16 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[9]}]
set_property -dict {PACKAGE_PIN T17 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[10]}]
set_property -dict {PACKAGE_PIN J21 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[11]}]
set_property -dict {PACKAGE_PIN J22 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[12]}]
set_property -dict {PACKAGE_PIN R20 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[13]}]
set_property -dict {PACKAGE_PIN R21 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[14]}]
set_property -dict {PACKAGE_PIN R19 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[15]}]
set_property -dict {PACKAGE_PIN T19 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[16]}]
set_property -dict {PACKAGE_PIN N17 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[17]}]
set_property -dict {PACKAGE_PIN N18 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[18]}]
set_property -dict {PACKAGE_PIN P20 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[19]}]
set_property -dict {PACKAGE_PIN P21 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[20]}]
set_property -dict {PACKAGE_PIN L17 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[21]}]
set_property -dict {PACKAGE_PIN M17 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[22]}]
set_property -dict {PACKAGE_PIN K19 IOSTANDARD LVCMOS33 PULLTYPE PULLDOWN} [get_ports {cl_data[23]}]

# Pmod JA (bank 13, 3.3 V): CAN0 and I2C0 of the PS through EMIO (docs/pl/top.md has the wiring)
# JA1 = TXD and JA2 = RXD of a 3.3 V CAN transceiver board (SN65HVD230 / TCAN330 class), JA5 GND, JA6 3V3
set_property -dict {PACKAGE_PIN Y11 IOSTANDARD LVCMOS33} [get_ports can_tx]
# (pulled up: with no transceiver plugged in, CAN_RX reads recessive and the controller can join an
#  idle bus instead of staying in configuration mode)
set_property -dict {PACKAGE_PIN AA11 IOSTANDARD LVCMOS33 PULLTYPE PULLUP} [get_ports can_rx]
# JA7 = SCL and JA8 = SDA to the camera sensor (open drain; the weak pull-ups only help a short cable,
# fit 2.2 kOhm to 3V3 on the sensor side)
set_property -dict {PACKAGE_PIN AB11 IOSTANDARD LVCMOS33 PULLTYPE PULLUP} [get_ports i2c_scl]
set_property -dict {PACKAGE_PIN AB10 IOSTANDARD LVCMOS33 PULLTYPE PULLUP} [get_ports i2c_sda]

# two of the user LEDs: LD0 frame-done interrupt, LD1 camera FIFO overflow
set_property -dict {PACKAGE_PIN T22 IOSTANDARD LVCMOS33} [get_ports {led[0]}]
set_property -dict {PACKAGE_PIN T21 IOSTANDARD LVCMOS33} [get_ports {led[1]}]
