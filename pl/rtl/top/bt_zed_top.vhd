-- SPDX-License-Identifier: MIT
-- bt_zed_top: the XC7Z020 on the ZedBoard. PS7 (general-purpose master 0,
-- FCLK0 = 100 MHz, IRQ_F2P[0] region available and [1] frame done, i.e. GIC
-- interrupt IDs 61 and 62 / shared peripheral interrupts 29 and 30), the AXI3
-- port narrowed to AXI4-Lite (IDs echoed, single beats), the CameraLink base
-- input from a DS90CR288A-class receiver on an FMC add-on (3 x 8 bits, frame,
-- line and data valid, pixel clock up to 85 MHz) crossed into the 100 MHz domain
-- by a 16-entry asynchronous FIFO, an optional Bayer-to-grey stage, the built-in
-- test pattern selected by register, and bt_axi_blob.
-- Vendor primitives (PS7, BUFG) appear here and nowhere else.
-- Doc: docs/pl/top.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_zed_top is
  generic (
    MAX_W_G  : positive := 1023;
    MAX_H_G  : positive := 1024;
    LABELS_G : positive := 512;
    JQ_G     : positive := 128;
    BAYER_G  : boolean := false
  );
  port (
    -- processing system pins
    DDR_Addr    : inout std_logic_vector(14 downto 0);
    DDR_BankAddr: inout std_logic_vector(2 downto 0);
    DDR_CAS_n   : inout std_logic;
    DDR_CKE     : inout std_logic;
    DDR_Clk     : inout std_logic;
    DDR_Clk_n   : inout std_logic;
    DDR_CS_n    : inout std_logic;
    DDR_DM      : inout std_logic_vector(3 downto 0);
    DDR_DQ      : inout std_logic_vector(31 downto 0);
    DDR_DQS     : inout std_logic_vector(3 downto 0);
    DDR_DQS_n   : inout std_logic_vector(3 downto 0);
    DDR_DRSTB   : inout std_logic;
    DDR_ODT     : inout std_logic;
    DDR_RAS_n   : inout std_logic;
    DDR_VRN     : inout std_logic;
    DDR_VRP     : inout std_logic;
    DDR_WEB     : inout std_logic;
    FIXED_IO_MIO      : inout std_logic_vector(53 downto 0);
    FIXED_IO_PS_CLK   : inout std_logic;
    FIXED_IO_PS_PORB  : inout std_logic;
    FIXED_IO_PS_SRSTB : inout std_logic;
    -- CameraLink base (FMC add-on, see pl/constraints/zedboard.xdc)
    cl_clk      : in  std_logic;
    cl_fval     : in  std_logic;
    cl_lval     : in  std_logic;
    cl_dval     : in  std_logic;
    cl_data     : in  std_logic_vector(23 downto 0);
    led         : out std_logic_vector(1 downto 0)
  );
end entity;

architecture rtl of bt_zed_top is
  component PS7 is  -- Zynq-7000 processing system (black box for synthesis)
    port (
      DDRA : inout std_logic_vector(14 downto 0); DDRBA : inout std_logic_vector(2 downto 0);
      DDRCASB : inout std_logic; DDRCKE : inout std_logic; DDRCKP : inout std_logic; DDRCKN : inout std_logic;
      DDRCSB : inout std_logic; DDRDM : inout std_logic_vector(3 downto 0);
      DDRDQ : inout std_logic_vector(31 downto 0); DDRDQSP : inout std_logic_vector(3 downto 0);
      DDRDQSN : inout std_logic_vector(3 downto 0); DDRDRSTB : inout std_logic; DDRODT : inout std_logic;
      DDRRASB : inout std_logic; DDRVRN : inout std_logic; DDRVRP : inout std_logic; DDRWEB : inout std_logic;
      MIO : inout std_logic_vector(53 downto 0); PSCLK : inout std_logic; PSPORB : inout std_logic;
      PSSRSTB : inout std_logic;
      FCLKCLK : out std_logic_vector(3 downto 0); FCLKRESETN : out std_logic_vector(3 downto 0);
      IRQF2P : in std_logic_vector(19 downto 0);
      MAXIGP0ACLK : in std_logic;
      MAXIGP0ARADDR : out std_logic_vector(31 downto 0); MAXIGP0ARID : out std_logic_vector(11 downto 0);
      MAXIGP0ARPROT : out std_logic_vector(2 downto 0); MAXIGP0ARVALID : out std_logic; MAXIGP0ARREADY : in std_logic;
      MAXIGP0RDATA : in std_logic_vector(31 downto 0); MAXIGP0RID : in std_logic_vector(11 downto 0);
      MAXIGP0RRESP : in std_logic_vector(1 downto 0); MAXIGP0RLAST : in std_logic; MAXIGP0RVALID : in std_logic;
      MAXIGP0RREADY : out std_logic;
      MAXIGP0AWADDR : out std_logic_vector(31 downto 0); MAXIGP0AWID : out std_logic_vector(11 downto 0);
      MAXIGP0AWPROT : out std_logic_vector(2 downto 0); MAXIGP0AWVALID : out std_logic; MAXIGP0AWREADY : in std_logic;
      MAXIGP0WDATA : out std_logic_vector(31 downto 0); MAXIGP0WSTRB : out std_logic_vector(3 downto 0);
      MAXIGP0WVALID : out std_logic; MAXIGP0WREADY : in std_logic;
      MAXIGP0BID : in std_logic_vector(11 downto 0); MAXIGP0BRESP : in std_logic_vector(1 downto 0);
      MAXIGP0BVALID : in std_logic; MAXIGP0BREADY : out std_logic
    );
  end component;

  component BUFG is
    port (I : in std_logic; O : out std_logic);
  end component;

  signal clk, cam_clk, aresetn : std_logic;
  signal fclk_v, fclk_rst_v : std_logic_vector(3 downto 0);
  signal irq : std_logic_vector(19 downto 0) := (others => '0');
  signal araddr, awaddr : std_logic_vector(31 downto 0);
  signal arid, awid, rid, bid : std_logic_vector(11 downto 0) := (others => '0');
  signal arprot, awprot : std_logic_vector(2 downto 0);
  signal arvalid, arready, rvalid, rready, awvalid, awready, wvalid, wready, bvalid, bready : std_logic;
  signal rdata, wdata : std_logic_vector(31 downto 0);
  signal wstrb : std_logic_vector(3 downto 0);
  signal rresp, bresp : std_logic_vector(1 downto 0);
  signal c_fv, c_lv, c_dv, t_fv, t_lv, t_dv, g_fv, g_lv, g_dv, s_fv, s_lv, s_dv : std_logic;
  signal c_data, t_data, g_data, s_data : std_logic_vector(23 downto 0);
  signal c_keep, t_keep, g_keep, s_keep : std_logic_vector(2 downto 0);
  signal use_pattern, irq_region, irq_frame, cam_ovf, rst : std_logic;
begin
  u_ps7 : PS7
    port map (
      DDRA => DDR_Addr, DDRBA => DDR_BankAddr, DDRCASB => DDR_CAS_n, DDRCKE => DDR_CKE, DDRCKP => DDR_Clk,
      DDRCKN => DDR_Clk_n, DDRCSB => DDR_CS_n, DDRDM => DDR_DM, DDRDQ => DDR_DQ, DDRDQSP => DDR_DQS,
      DDRDQSN => DDR_DQS_n, DDRDRSTB => DDR_DRSTB, DDRODT => DDR_ODT, DDRRASB => DDR_RAS_n, DDRVRN => DDR_VRN,
      DDRVRP => DDR_VRP, DDRWEB => DDR_WEB, MIO => FIXED_IO_MIO, PSCLK => FIXED_IO_PS_CLK,
      PSPORB => FIXED_IO_PS_PORB, PSSRSTB => FIXED_IO_PS_SRSTB,
      FCLKCLK => fclk_v, FCLKRESETN => fclk_rst_v, IRQF2P => irq, MAXIGP0ACLK => clk,
      MAXIGP0ARADDR => araddr, MAXIGP0ARID => arid, MAXIGP0ARPROT => arprot, MAXIGP0ARVALID => arvalid,
      MAXIGP0ARREADY => arready, MAXIGP0RDATA => rdata, MAXIGP0RID => rid, MAXIGP0RRESP => rresp,
      MAXIGP0RLAST => '1', MAXIGP0RVALID => rvalid, MAXIGP0RREADY => rready,
      MAXIGP0AWADDR => awaddr, MAXIGP0AWID => awid, MAXIGP0AWPROT => awprot, MAXIGP0AWVALID => awvalid,
      MAXIGP0AWREADY => awready, MAXIGP0WDATA => wdata, MAXIGP0WSTRB => wstrb, MAXIGP0WVALID => wvalid,
      MAXIGP0WREADY => wready, MAXIGP0BID => bid, MAXIGP0BRESP => bresp, MAXIGP0BVALID => bvalid,
      MAXIGP0BREADY => bready);

  u_bufg_core : BUFG port map (I => fclk_v(0), O => clk);
  u_bufg_cam  : BUFG port map (I => cl_clk, O => cam_clk);
  aresetn <= fclk_rst_v(0);
  rst     <= not aresetn;

  -- AXI3 to AXI4-Lite: the PS issues single-beat accesses here; IDs are returned with the response
  p_ids : process (clk)
  begin
    if rising_edge(clk) then
      if arvalid = '1' and arready = '1' then rid <= arid; end if;
      if awvalid = '1' and awready = '1' then bid <= awid; end if;
    end if;
  end process;

  u_cdc : entity work.bt_cdc_fifo
    generic map (DEPTH_LOG2_G => 4)
    port map (Cam_Clk => cam_clk, Cam_Rst => '0', Cam_Fv => cl_fval, Cam_Lv => cl_lval, Cam_Dv => cl_dval,
              Cam_Data => cl_data, Cam_Keep => "111", Cam_Overflow => cam_ovf, Clk => clk, Rst => rst,
              Out_Fv => c_fv, Out_Lv => c_lv, Out_Dv => c_dv, Out_Data => c_data, Out_Keep => c_keep);

  u_pattern : entity work.bt_test_pattern
    generic map (WIDTH_G => MAX_W_G, HEIGHT_G => MAX_H_G, SPOTS_G => 4, SIZE_G => 6, FRAME_GAP_G => 1000)
    port map (Clk => clk, Rst => rst, Enable => use_pattern, Out_Fv => t_fv, Out_Lv => t_lv, Out_Dv => t_dv,
              Out_Data => t_data, Out_Keep => t_keep);

  g_bayer : if BAYER_G generate
    u_bayer : entity work.bt_bayer_grey
      generic map (MAX_W_G => MAX_W_G)
      port map (Clk => clk, Rst => rst, Enable => '1', In_Fv => c_fv, In_Lv => c_lv, In_Dv => c_dv,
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
                 FIFO_DEPTH_G => 64, ADDR_W_G => 8)
    port map (s_axi_aclk => clk, s_axi_aresetn => aresetn, s_axi_awaddr => awaddr(7 downto 0),
              s_axi_awprot => awprot, s_axi_awvalid => awvalid, s_axi_awready => awready, s_axi_wdata => wdata,
              s_axi_wstrb => wstrb, s_axi_wvalid => wvalid, s_axi_wready => wready, s_axi_bresp => bresp,
              s_axi_bvalid => bvalid, s_axi_bready => bready, s_axi_araddr => araddr(7 downto 0),
              s_axi_arprot => arprot, s_axi_arvalid => arvalid, s_axi_arready => arready, s_axi_rdata => rdata,
              s_axi_rresp => rresp, s_axi_rvalid => rvalid, s_axi_rready => rready,
              cam_fv => s_fv, cam_lv => s_lv, cam_dv => s_dv, cam_data => s_data, cam_keep => s_keep,
              test_pattern => use_pattern, irq_region => irq_region, irq_frame => irq_frame);

  irq(0) <= irq_region;  -- IRQ_F2P[0]: GIC ID 61
  irq(1) <= irq_frame;   -- IRQ_F2P[1]: GIC ID 62
  led(0) <= irq_frame;
  led(1) <= cam_ovf;
end architecture;
