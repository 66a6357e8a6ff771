-- SPDX-License-Identifier: MIT
-- bt_zed_pl: everything of the ZedBoard design that is not a vendor primitive,
-- between the PS7's general-purpose AXI3 port and the camera pins: the resets
-- (FCLK_RESET0_N synchronised into the core clock and into the camera clock),
-- the AXI3 port served beat by beat (bt_axi3_lite), the camera inputs captured
-- in input registers (IOB flip-flops on the board), the camera clock crossing
-- (bt_cdc_fifo, with its lost-word count into cam_fifo_lost), an optional
-- Bayer-to-grey stage, the built-in test pattern selected by register, and
-- bt_axi_blob at BASE_ADDR_G. bt_zed_top wraps it with the PS7, the clock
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
    -- 0: the camera is CameraLink base (3 pixels a clock on Cam_Data, Cam_Dval); 10 or 12: a parallel
    -- sensor (MT9V034, MT9P031) on Cam_Data(PARALLEL_W_G - 1 downto 0), one pixel a clock, packed into
    -- beats by bt_parallel_in (Cam_Dval unused); docs/camera.md
    PARALLEL_W_G : natural := 0;
    BASE_ADDR_G : natural  := 16#43C00000#   -- M_AXI_GP0 window of the PS7
  );
  port (
    Clk           : in  std_logic;   -- FCLK0 (core and bus)
    Rst_n         : in  std_logic;   -- FCLK_RESET0_N, asynchronous to both clocks
    -- AXI3 slave: the PS7's M_AXI_GP0 (UG585 ch. 5), IDs, bursts of 1..16 beats
    s_axi_awid    : in  std_logic_vector(11 downto 0);
    s_axi_awaddr  : in  std_logic_vector(31 downto 0);
    s_axi_awlen   : in  std_logic_vector(7 downto 0);  -- AXI3: 4 bits, zero-extended
    s_axi_awsize  : in  std_logic_vector(2 downto 0);
    s_axi_awburst : in  std_logic_vector(1 downto 0);
    s_axi_awprot  : in  std_logic_vector(2 downto 0);
    s_axi_awvalid : in  std_logic;
    s_axi_awready : out std_logic;
    s_axi_wdata   : in  std_logic_vector(31 downto 0);
    s_axi_wstrb   : in  std_logic_vector(3 downto 0);
    s_axi_wlast   : in  std_logic;
    s_axi_wvalid  : in  std_logic;
    s_axi_wready  : out std_logic;
    s_axi_bid     : out std_logic_vector(11 downto 0);
    s_axi_bresp   : out std_logic_vector(1 downto 0);
    s_axi_bvalid  : out std_logic;
    s_axi_bready  : in  std_logic;
    s_axi_arid    : in  std_logic_vector(11 downto 0);
    s_axi_araddr  : in  std_logic_vector(31 downto 0);
    s_axi_arlen   : in  std_logic_vector(7 downto 0);
    s_axi_arsize  : in  std_logic_vector(2 downto 0);
    s_axi_arburst : in  std_logic_vector(1 downto 0);
    s_axi_arprot  : in  std_logic_vector(2 downto 0);
    s_axi_arvalid : in  std_logic;
    s_axi_arready : out std_logic;
    s_axi_rid     : out std_logic_vector(11 downto 0);
    s_axi_rdata   : out std_logic_vector(31 downto 0);
    s_axi_rresp   : out std_logic_vector(1 downto 0);
    s_axi_rlast   : out std_logic;
    s_axi_rvalid  : out std_logic;
    s_axi_rready  : in  std_logic;
    -- CameraLink base (or a parallel sensor: PARALLEL_W_G), camera clock domain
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
  signal rst, rst_n_core, cam_rst : std_logic;
  -- camera inputs in registers right behind the pads (IOB flip-flops: the capture does not depend on
  -- placement; no reset, which IOB packing would not allow with every tool)
  signal i_fv, i_lv, i_dv : std_logic := '0';
  signal i_data : std_logic_vector(23 downto 0) := (others => '0');
  attribute IOB : string;
  attribute IOB of i_fv, i_lv, i_dv, i_data : signal is "TRUE";
  -- the AXI3 port's beats as AXI4-Lite accesses
  signal l_awaddr, l_araddr, l_wdata, l_rdata : std_logic_vector(31 downto 0);
  signal l_awprot, l_arprot : std_logic_vector(2 downto 0);
  signal l_wstrb : std_logic_vector(3 downto 0);
  signal l_bresp, l_rresp : std_logic_vector(1 downto 0);
  signal l_awvalid, l_awready, l_wvalid, l_wready, l_bvalid, l_bready : std_logic;
  signal l_arvalid, l_arready, l_rvalid, l_rready : std_logic;
  signal c_fv, c_lv, c_dv, t_fv, t_lv, t_dv, g_fv, g_lv, g_dv, s_fv, s_lv, s_dv : std_logic;
  signal c_data, t_data, g_data, s_data : std_logic_vector(23 downto 0);
  signal c_keep, t_keep, g_keep, s_keep : std_logic_vector(2 downto 0);
  signal use_pattern, irq_f, cam_ovf : std_logic;
  signal p_fv, p_lv, p_dv : std_logic;
  signal p_data : std_logic_vector(23 downto 0);
  signal p_keep : std_logic_vector(2 downto 0);
  signal cam_lost : unsigned(15 downto 0);
begin
  -- FCLK_RESET0_N into each clock domain; the camera side is reset with the core (its pointers, its
  -- overflow flag and lost-word count), as far as the camera clock runs
  u_rst_core : entity work.bt_reset_sync port map (Clk => Clk, Rst_In_n => Rst_n, Rst_Out => rst);
  u_rst_cam  : entity work.bt_reset_sync port map (Clk => Cam_Clk, Rst_In_n => Rst_n, Rst_Out => cam_rst);
  rst_n_core <= not rst;

  p_cam_in : process (Cam_Clk)
  begin
    if rising_edge(Cam_Clk) then
      i_fv <= Cam_Fval;
      i_lv <= Cam_Lval;
      i_dv <= Cam_Dval;
      i_data <= Cam_Data;
    end if;
  end process;

  u_axi3 : entity work.bt_axi3_lite
    generic map (ID_W_G => 12, ADDR_W_G => 32)
    port map (Clk => Clk, Rst => rst,
              s_awid => s_axi_awid, s_awaddr => s_axi_awaddr, s_awlen => s_axi_awlen, s_awsize => s_axi_awsize,
              s_awburst => s_axi_awburst, s_awprot => s_axi_awprot, s_awvalid => s_axi_awvalid,
              s_awready => s_axi_awready, s_wdata => s_axi_wdata, s_wstrb => s_axi_wstrb, s_wlast => s_axi_wlast,
              s_wvalid => s_axi_wvalid, s_wready => s_axi_wready, s_bid => s_axi_bid, s_bresp => s_axi_bresp,
              s_bvalid => s_axi_bvalid, s_bready => s_axi_bready, s_arid => s_axi_arid, s_araddr => s_axi_araddr,
              s_arlen => s_axi_arlen, s_arsize => s_axi_arsize, s_arburst => s_axi_arburst,
              s_arprot => s_axi_arprot, s_arvalid => s_axi_arvalid, s_arready => s_axi_arready,
              s_rid => s_axi_rid, s_rdata => s_axi_rdata, s_rresp => s_axi_rresp, s_rlast => s_axi_rlast,
              s_rvalid => s_axi_rvalid, s_rready => s_axi_rready,
              m_awaddr => l_awaddr, m_awprot => l_awprot, m_awvalid => l_awvalid, m_awready => l_awready,
              m_wdata => l_wdata, m_wstrb => l_wstrb, m_wvalid => l_wvalid, m_wready => l_wready,
              m_bresp => l_bresp, m_bvalid => l_bvalid, m_bready => l_bready, m_araddr => l_araddr,
              m_arprot => l_arprot, m_arvalid => l_arvalid, m_arready => l_arready, m_rdata => l_rdata,
              m_rresp => l_rresp, m_rvalid => l_rvalid, m_rready => l_rready);

  -- CameraLink: the receiver marks every pixel of a beat valid; camera_format.line_width removes the
  -- padding. A parallel sensor: its pixels packed into beats, the last of a line keeping its own pixels.
  g_cameralink : if PARALLEL_W_G = 0 generate
    p_fv <= i_fv;
    p_lv <= i_lv;
    p_dv <= i_dv;
    p_data <= i_data;
    p_keep <= "111";
  end generate;
  g_parallel : if PARALLEL_W_G > 0 generate
    u_pack : entity work.bt_parallel_in
      generic map (DATA_W_G => PARALLEL_W_G)
      port map (Clk => Cam_Clk, Rst => cam_rst, In_Fv => i_fv, In_Lv => i_lv,
                In_Data => i_data(PARALLEL_W_G - 1 downto 0), Out_Fv => p_fv, Out_Lv => p_lv, Out_Dv => p_dv,
                Out_Data => p_data, Out_Keep => p_keep);
  end generate;

  u_cdc : entity work.bt_cdc_fifo
    generic map (DEPTH_LOG2_G => 4)
    port map (Cam_Clk => Cam_Clk, Cam_Rst => cam_rst, Cam_Fv => p_fv, Cam_Lv => p_lv, Cam_Dv => p_dv,
              Cam_Data => p_data, Cam_Keep => p_keep, Cam_Overflow => cam_ovf, Clk => Clk, Rst => rst,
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
    port map (s_axi_aclk => Clk, s_axi_aresetn => rst_n_core, s_axi_awaddr => l_awaddr,
              s_axi_awprot => l_awprot, s_axi_awvalid => l_awvalid, s_axi_awready => l_awready,
              s_axi_wdata => l_wdata, s_axi_wstrb => l_wstrb, s_axi_wvalid => l_wvalid,
              s_axi_wready => l_wready, s_axi_bresp => l_bresp, s_axi_bvalid => l_bvalid,
              s_axi_bready => l_bready, s_axi_araddr => l_araddr, s_axi_arprot => l_arprot,
              s_axi_arvalid => l_arvalid, s_axi_arready => l_arready, s_axi_rdata => l_rdata,
              s_axi_rresp => l_rresp, s_axi_rvalid => l_rvalid, s_axi_rready => l_rready,
              cam_fv => s_fv, cam_lv => s_lv, cam_dv => s_dv, cam_data => s_data, cam_keep => s_keep,
              cam_lost => std_logic_vector(resize(cam_lost, 32)), test_pattern => use_pattern,
              irq_region => Irq_Region, irq_frame => irq_f);

  Irq_Frame <= irq_f;
  Led(0) <= irq_f;
  Led(1) <= cam_ovf;
end architecture;
