-- SPDX-License-Identifier: MIT
-- bt_ps7_bfm_pkg: the wires between the simulation model of the PS7 (PS7.vhd
-- in this folder, which replaces Xilinx's PS7 primitive in simulation) and the
-- testbench top bt_zed_top_tb, whose ports cocotb drives. The behaviour of the
-- processing system (FCLK, FCLK_RESET0_N released out of step with it, AXI3
-- bursts with IDs, the EMIO tristate polarity) lives in tests/top/ps7_bfm.py.
-- Each signal has one driver: PS7 outputs are driven by the testbench top,
-- PS7 inputs by the PS7 model.
library ieee;
use ieee.std_logic_1164.all;

package bt_ps7_bfm_pkg is
  -- outputs of the PS7
  signal ps_fclk, ps_fclk_resetn : std_logic := '0';
  signal ps_awid, ps_arid, ps_wid : std_logic_vector(11 downto 0) := (others => '0');
  signal ps_awaddr, ps_araddr, ps_wdata : std_logic_vector(31 downto 0) := (others => '0');
  signal ps_awlen, ps_arlen, ps_wstrb : std_logic_vector(3 downto 0) := (others => '0');
  signal ps_awsize, ps_arsize, ps_awburst, ps_arburst : std_logic_vector(1 downto 0) := (others => '0');
  signal ps_awprot, ps_arprot : std_logic_vector(2 downto 0) := (others => '0');
  signal ps_awvalid, ps_arvalid, ps_wvalid, ps_wlast, ps_bready, ps_rready : std_logic := '0';
  signal ps_scl_o, ps_scl_tn, ps_sda_o, ps_sda_tn, ps_can_tx : std_logic := '0';
  signal ps_gpio_o, ps_gpio_tn : std_logic_vector(63 downto 0) := (others => '0');
  -- inputs of the PS7
  signal ps_awready, ps_arready, ps_wready, ps_bvalid, ps_rvalid, ps_rlast : std_logic := '0';
  signal ps_bid, ps_rid : std_logic_vector(11 downto 0) := (others => '0');
  signal ps_bresp, ps_rresp : std_logic_vector(1 downto 0) := (others => '0');
  signal ps_rdata : std_logic_vector(31 downto 0) := (others => '0');
  signal ps_irq : std_logic_vector(19 downto 0) := (others => '0');
  signal ps_aclk, ps_scl_i, ps_sda_i, ps_can_rx : std_logic := '0';
  signal ps_gpio_i : std_logic_vector(63 downto 0) := (others => '0');
end package;
