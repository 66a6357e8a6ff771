-- SPDX-License-Identifier: MIT
-- bt_zed_top_open: the ZedBoard design for the open flow (Yosys synth_xilinx,
-- nextpnr-himbaechel's xilinx architecture). It is bt_zed_top without the
-- PS7's own pins: DDR, MIO, PS_CLK, PS_PORB and PS_SRSTB are dedicated pins of
-- the processing system that need no fabric I/O buffer and no constraint, but
-- nextpnr makes every top-level port a fabric pad (and stops where one has no
-- PACKAGE_PIN), and synth_xilinx puts an IOBUF on every inout top-level port.
-- So here they are left open inside, and the ports are only the fabric's own:
-- the camera, Pmod JA (CAN, I2C) and the LEDs.
-- Doc: docs/pl/top.md
library ieee;
use ieee.std_logic_1164.all;
use work.bt_core_pkg.all;

entity bt_zed_top_open is
  generic (
    MAX_W_G  : positive := 1023;
    MAX_H_G  : positive := 1024;
    LABELS_G : positive := labels_for(MAX_W_G);
    JQ_G     : positive := join_for(MAX_W_G);
    BAYER_G  : boolean := false;
    PARALLEL_W_G : natural := 0  -- bt_zed_pl: 0 CameraLink on the FMC, 10/12 a parallel sensor on its pins
  );
  port (
    cl_clk  : in  std_logic;
    cl_fval : in  std_logic;
    cl_lval : in  std_logic;
    cl_dval : in  std_logic;
    cl_data : in  std_logic_vector(23 downto 0);
    can_tx  : out std_logic;
    can_rx  : in  std_logic;
    i2c_scl : inout std_logic;
    i2c_sda : inout std_logic;
    led     : out std_logic_vector(1 downto 0)
  );
end entity;

architecture rtl of bt_zed_top_open is
begin
  u_top : entity work.bt_zed_top
    generic map (MAX_W_G => MAX_W_G, MAX_H_G => MAX_H_G, LABELS_G => LABELS_G, JQ_G => JQ_G, BAYER_G => BAYER_G,
                 PARALLEL_W_G => PARALLEL_W_G)
    port map (DDR_Addr => open, DDR_BankAddr => open, DDR_CAS_n => open, DDR_CKE => open, DDR_Clk => open,
              DDR_Clk_n => open, DDR_CS_n => open, DDR_DM => open, DDR_DQ => open, DDR_DQS => open,
              DDR_DQS_n => open, DDR_DRSTB => open, DDR_ODT => open, DDR_RAS_n => open, DDR_VRN => open,
              DDR_VRP => open, DDR_WEB => open, FIXED_IO_MIO => open, FIXED_IO_PS_CLK => open,
              FIXED_IO_PS_PORB => open, FIXED_IO_PS_SRSTB => open,
              cl_clk => cl_clk, cl_fval => cl_fval, cl_lval => cl_lval, cl_dval => cl_dval, cl_data => cl_data,
              can_tx => can_tx, can_rx => can_rx, i2c_scl => i2c_scl, i2c_sda => i2c_sda, led => led);
end architecture;
