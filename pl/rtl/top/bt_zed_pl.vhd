-- SPDX-License-Identifier: MIT
-- bt_zed_pl: everything of the ZedBoard design that is not a vendor primitive,
-- between the PS7's general-purpose AXI port and the camera pins: the camera
-- clock crossing (bt_cdc_fifo, with its lost-word count into cam_fifo_lost), an
-- optional Bayer-to-grey stage, the built-in test pattern selected by register,
-- and bt_axi_blob at BASE_ADDR_G. bt_zed_top wraps it with the PS7, the clock
-- buffers and the I/O buffers; testbenches drive it directly with both clocks.
-- Doc: docs/pl/top.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_zed_pl is
  generic (
    MAX_W_G     : positive := 1023;
    MAX_H_G     : positive := 1024;
    LABELS_G    : positive := labels_for(MAX_W_G);  -- the worst-case bound, docs/pl/core.md
    JQ_G        : positive := join_for(MAX_W_G);  -- the worst-case bound
    FIFO_G      : positive := 64;
    BAYER_G     : boolean  := false;
    BASE_ADDR_G : natural  := 16#43C00000#   -- M_AXI_GP0 window of the PS7
  );
  port (
    Clk           : in  std_logic;   -- FCLK0 (core and bus)
    Rst_n         : in  std_logic;   -- FCLK_RESET0_N
    -- AXI4-Lite slave (the PS7's AXI3 port carries single-beat accesses here)
    s_axi_awaddr  : in  std_logic_vector(31 downto 0);
    s_axi_awprot  : in  std_logic_vector(2 downto 0);
    s_axi_awvalid : in  std_logic;
    s_axi_awready : out std_logic;
    s_axi_wdata   : in  std_logic_vector(31 downto 0);
    s_axi_wstrb   : in  std_logic_vector(3 downto 0);
    s_axi_wvalid  : in  std_logic;
    s_axi_wready  : out std_logic;
    s_axi_bresp   : out std_logic_vector(1 downto 0);
    s_axi_bvalid  : out std_logic;
    s_axi_bready  : in  std_logic;
    s_axi_araddr  : in  std_logic_vector(31 downto 0);
    s_axi_arprot  : in  std_logic_vector(2 downto 0);
    s_axi_arvalid : in  std_logic;
    s_axi_arready : out std_logic;
    s_axi_rdata   : out std_logic_vector(31 downto 0);
    s_axi_rresp   : out std_logic_vector(1 downto 0);
    s_axi_rvalid  : out std_logic;
    s_axi_rready  : in  std_logic;
    -- CameraLink base, camera clock domain
    Cam_Clk       : in  std_logic;
    Cam_Fval      : in  std_logic;
    Cam_Lval      : in  std_logic;
    Cam_Dval      : in  std_logic;
    Cam_Data      : in  std_logic_vector(23 downto 0);
    -- interrupts and LEDs
    Irq_Region    : out std_logic;
    Irq_Frame     : out std_logic;
    Led           : out std_logic_vector(1 downto 0)
  );
end entity;

architecture rtl of bt_zed_pl is
  signal rst : std_logic;
  signal c_fv, c_lv, c_dv, t_fv, t_lv, t_dv, g_fv, g_lv, g_dv, s_fv, s_lv, s_dv : std_logic;
  signal c_data, t_data, g_data, s_data : std_logic_vector(23 downto 0);
  signal c_keep, t_keep, g_keep, s_keep : std_logic_vector(2 downto 0);
  signal use_pattern, irq_f, cam_ovf : std_logic;
  signal cam_lost : unsigned(15 downto 0);
begin
  rst <= not Rst_n;

  -- the receiver marks every pixel of a beat valid; camera_format.line_width removes the padding
  u_cdc : entity work.bt_cdc_fifo
    generic map (DEPTH_LOG2_G => 4)
    port map (Cam_Clk => Cam_Clk, Cam_Rst => '0', Cam_Fv => Cam_Fval, Cam_Lv => Cam_Lval, Cam_Dv => Cam_Dval,
              Cam_Data => Cam_Data, Cam_Keep => "111", Cam_Overflow => cam_ovf, Clk => Clk, Rst => rst,
              Out_Fv => c_fv, Out_Lv => c_lv, Out_Dv => c_dv, Out_Data => c_data, Out_Keep => c_keep,
              Out_Lost => cam_lost);

  u_pattern : entity work.bt_test_pattern
    generic map (WIDTH_G => MAX_W_G, HEIGHT_G => MAX_H_G, SPOTS_G => 4, SIZE_G => 6, FRAME_GAP_G => 1000)
    port map (Clk => Clk, Rst => rst, Enable => use_pattern, Out_Fv => t_fv, Out_Lv => t_lv, Out_Dv => t_dv,
              Out_Data => t_data, Out_Keep => t_keep);

  g_bayer : if BAYER_G generate
    u_bayer : entity work.bt_bayer_grey
      generic map (MAX_W_G => MAX_W_G)
      port map (Clk => Clk, Rst => rst, Enable => '1', In_Fv => c_fv, In_Lv => c_lv, In_Dv => c_dv,
                In_Data => c_data, In_Keep => c_keep, Out_Fv => g_fv, Out_Lv => g_lv, Out_Dv => g_dv,
                Out_Data => g_data, Out_Keep => g_keep);
  else generate
    g_fv <= c_fv; g_lv <= c_lv; g_dv <= c_dv; g_data <= c_data; g_keep <= c_keep;
  end generate;

  -- stream selector: camera or test pattern (switch between frames)
  s_fv   <= t_fv   when use_pattern = '1' else g_fv;
  s_lv   <= t_lv   when use_pattern = '1' else g_lv;
  s_dv   <= t_dv   when use_pattern = '1' else g_dv;
  s_data <= t_data when use_pattern = '1' else g_data;
  s_keep <= t_keep when use_pattern = '1' else g_keep;

  u_blob : entity work.bt_axi_blob
    generic map (MAX_W_G => MAX_W_G, MAX_H_G => MAX_H_G, LABELS_G => LABELS_G, JQ_DEPTH_G => JQ_G,
                 FIFO_DEPTH_G => FIFO_G, ADDR_W_G => 32, BASE_ADDR_G => BASE_ADDR_G)
    port map (s_axi_aclk => Clk, s_axi_aresetn => Rst_n, s_axi_awaddr => s_axi_awaddr,
              s_axi_awprot => s_axi_awprot, s_axi_awvalid => s_axi_awvalid, s_axi_awready => s_axi_awready,
              s_axi_wdata => s_axi_wdata, s_axi_wstrb => s_axi_wstrb, s_axi_wvalid => s_axi_wvalid,
              s_axi_wready => s_axi_wready, s_axi_bresp => s_axi_bresp, s_axi_bvalid => s_axi_bvalid,
              s_axi_bready => s_axi_bready, s_axi_araddr => s_axi_araddr, s_axi_arprot => s_axi_arprot,
              s_axi_arvalid => s_axi_arvalid, s_axi_arready => s_axi_arready, s_axi_rdata => s_axi_rdata,
              s_axi_rresp => s_axi_rresp, s_axi_rvalid => s_axi_rvalid, s_axi_rready => s_axi_rready,
              cam_fv => s_fv, cam_lv => s_lv, cam_dv => s_dv, cam_data => s_data, cam_keep => s_keep,
              cam_lost => std_logic_vector(resize(cam_lost, 32)), test_pattern => use_pattern,
              irq_region => Irq_Region, irq_frame => irq_f);

  Irq_Frame <= irq_f;
  Led(0) <= irq_f;
  Led(1) <= cam_ovf;
end architecture;
