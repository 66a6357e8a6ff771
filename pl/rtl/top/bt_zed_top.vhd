-- SPDX-License-Identifier: MIT
-- bt_zed_top: the XC7Z020 on the ZedBoard. PS7 (general-purpose master 0,
-- FCLK0 = 100 MHz, IRQ_F2P[0] result available and [1] frame done, i.e. GIC
-- interrupt IDs 61 and 62 / shared peripheral interrupts 29 and 30), its AXI3
-- port (IDs, bursts: bt_zed_pl serves them beat by beat), CAN0 through EMIO to
-- Pmod JA (TX, RX for a 3.3 V transceiver), I2C0 through EMIO to Pmod JA
-- (open drain, for the camera sensor's window registers), and bt_zed_pl: the
-- CameraLink base input from a DS90CR288A-class receiver on an FMC add-on
-- crossed into the 100 MHz domain, Bayer, test pattern, bt_axi_blob.
-- Vendor primitives (PS7, BUFG, IOBUF) appear here and nowhere else. The PS7's
-- own pins (DDR, MIO, PS_CLK/PORB/SRSTB) are ports here, as Vivado wants them;
-- bt_zed_top_open is this design without them, for the open flow (nextpnr).
-- Doc: docs/pl/top.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_zed_top is
  generic (
    MAX_W_G  : positive := 1023;
    MAX_H_G  : positive := 1024;
    LABELS_G : positive := labels_for(MAX_W_G);  -- the worst-case bound, docs/pl/core.md
    JQ_G     : positive := join_for(MAX_W_G);  -- the worst-case bound
    BAYER_G  : boolean := false;
    -- 0: CameraLink base from the FMC receiver; 10 or 12: a parallel sensor (MT9V034, MT9P031) on the same
    -- FMC pins: PIXCLK on cl_clk (LA00_CC_P, clock capable), FRAME_VALID/LINE_VALID on cl_fval/cl_lval,
    -- D on cl_data's low bits (docs/camera.md "Wiring")
    PARALLEL_W_G : natural := 0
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
    -- Pmod JA: CAN0 to a 3.3 V transceiver, I2C0 to the camera sensor
    can_tx      : out std_logic;
    can_rx      : in  std_logic;
    i2c_scl     : inout std_logic;
    i2c_sda     : inout std_logic;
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
      MAXIGP0ARLEN : out std_logic_vector(3 downto 0); MAXIGP0ARSIZE : out std_logic_vector(1 downto 0);
      MAXIGP0ARBURST : out std_logic_vector(1 downto 0);
      MAXIGP0ARPROT : out std_logic_vector(2 downto 0); MAXIGP0ARVALID : out std_logic; MAXIGP0ARREADY : in std_logic;
      MAXIGP0RDATA : in std_logic_vector(31 downto 0); MAXIGP0RID : in std_logic_vector(11 downto 0);
      MAXIGP0RRESP : in std_logic_vector(1 downto 0); MAXIGP0RLAST : in std_logic; MAXIGP0RVALID : in std_logic;
      MAXIGP0RREADY : out std_logic;
      MAXIGP0AWADDR : out std_logic_vector(31 downto 0); MAXIGP0AWID : out std_logic_vector(11 downto 0);
      MAXIGP0AWLEN : out std_logic_vector(3 downto 0); MAXIGP0AWSIZE : out std_logic_vector(1 downto 0);
      MAXIGP0AWBURST : out std_logic_vector(1 downto 0);
      MAXIGP0AWPROT : out std_logic_vector(2 downto 0); MAXIGP0AWVALID : out std_logic; MAXIGP0AWREADY : in std_logic;
      MAXIGP0WDATA : out std_logic_vector(31 downto 0); MAXIGP0WSTRB : out std_logic_vector(3 downto 0);
      MAXIGP0WLAST : out std_logic; MAXIGP0WID : out std_logic_vector(11 downto 0);
      MAXIGP0WVALID : out std_logic; MAXIGP0WREADY : in std_logic;
      MAXIGP0BID : in std_logic_vector(11 downto 0); MAXIGP0BRESP : in std_logic_vector(1 downto 0);
      MAXIGP0BVALID : in std_logic; MAXIGP0BREADY : out std_logic;
      EMIOCAN0PHYTX : out std_logic; EMIOCAN0PHYRX : in std_logic;
      EMIOI2C0SCLI : in std_logic; EMIOI2C0SCLO : out std_logic; EMIOI2C0SCLTN : out std_logic;
      EMIOI2C0SDAI : in std_logic; EMIOI2C0SDAO : out std_logic; EMIOI2C0SDATN : out std_logic;
      EMIOGPIOI : in std_logic_vector(63 downto 0); EMIOGPIOO : out std_logic_vector(63 downto 0);
      EMIOGPIOTN : out std_logic_vector(63 downto 0)
    );
  end component;

  component IOBUF is
    port (I : in std_logic; T : in std_logic; O : out std_logic; IO : inout std_logic);
  end component;

  component BUFG is
    port (I : in std_logic; O : out std_logic);
  end component;

  signal clk, cam_clk, aresetn : std_logic;
  signal fclk_v, fclk_rst_v : std_logic_vector(3 downto 0);
  signal irq : std_logic_vector(19 downto 0) := (others => '0');
  signal araddr, awaddr : std_logic_vector(31 downto 0);
  signal arid, awid, rid, bid, wid : std_logic_vector(11 downto 0);
  signal arlen, awlen : std_logic_vector(3 downto 0);
  signal arsize, awsize, arburst, awburst : std_logic_vector(1 downto 0);
  signal wlast, rlast : std_logic;
  signal arprot, awprot : std_logic_vector(2 downto 0);
  signal arvalid, arready, rvalid, rready, awvalid, awready, wvalid, wready, bvalid, bready : std_logic;
  signal rdata, wdata : std_logic_vector(31 downto 0);
  signal wstrb : std_logic_vector(3 downto 0);
  signal rresp, bresp : std_logic_vector(1 downto 0);
  signal irq_region, irq_frame : std_logic;
  signal scl_i, scl_o, scl_tn, scl_t, sda_i, sda_o, sda_tn, sda_t : std_logic;
  signal gpio_i, gpio_o, gpio_tn : std_logic_vector(63 downto 0);
  signal gpio_scl_low, gpio_sda_low : std_logic;
begin
  u_ps7 : PS7
    port map (
      DDRA => DDR_Addr, DDRBA => DDR_BankAddr, DDRCASB => DDR_CAS_n, DDRCKE => DDR_CKE, DDRCKP => DDR_Clk,
      DDRCKN => DDR_Clk_n, DDRCSB => DDR_CS_n, DDRDM => DDR_DM, DDRDQ => DDR_DQ, DDRDQSP => DDR_DQS,
      DDRDQSN => DDR_DQS_n, DDRDRSTB => DDR_DRSTB, DDRODT => DDR_ODT, DDRRASB => DDR_RAS_n, DDRVRN => DDR_VRN,
      DDRVRP => DDR_VRP, DDRWEB => DDR_WEB, MIO => FIXED_IO_MIO, PSCLK => FIXED_IO_PS_CLK,
      PSPORB => FIXED_IO_PS_PORB, PSSRSTB => FIXED_IO_PS_SRSTB,
      FCLKCLK => fclk_v, FCLKRESETN => fclk_rst_v, IRQF2P => irq, MAXIGP0ACLK => clk,
      MAXIGP0ARADDR => araddr, MAXIGP0ARID => arid, MAXIGP0ARLEN => arlen, MAXIGP0ARSIZE => arsize,
      MAXIGP0ARBURST => arburst, MAXIGP0ARPROT => arprot, MAXIGP0ARVALID => arvalid,
      MAXIGP0ARREADY => arready, MAXIGP0RDATA => rdata, MAXIGP0RID => rid, MAXIGP0RRESP => rresp,
      MAXIGP0RLAST => rlast, MAXIGP0RVALID => rvalid, MAXIGP0RREADY => rready,
      MAXIGP0AWADDR => awaddr, MAXIGP0AWID => awid, MAXIGP0AWLEN => awlen, MAXIGP0AWSIZE => awsize,
      MAXIGP0AWBURST => awburst, MAXIGP0AWPROT => awprot, MAXIGP0AWVALID => awvalid,
      MAXIGP0AWREADY => awready, MAXIGP0WDATA => wdata, MAXIGP0WSTRB => wstrb, MAXIGP0WLAST => wlast,
      MAXIGP0WID => wid, MAXIGP0WVALID => wvalid,
      MAXIGP0WREADY => wready, MAXIGP0BID => bid, MAXIGP0BRESP => bresp, MAXIGP0BVALID => bvalid,
      MAXIGP0BREADY => bready, EMIOCAN0PHYTX => can_tx, EMIOCAN0PHYRX => can_rx,
      EMIOI2C0SCLI => scl_i, EMIOI2C0SCLO => scl_o, EMIOI2C0SCLTN => scl_tn,
      EMIOI2C0SDAI => sda_i, EMIOI2C0SDAO => sda_o, EMIOI2C0SDATN => sda_tn,
      EMIOGPIOI => gpio_i, EMIOGPIOO => gpio_o, EMIOGPIOTN => gpio_tn);

  -- I2C: the controller drives low or releases the line. The PS7's EMIO tristate outputs are active
  -- low (..TN = 0: released); an IOBUF's T is active high (1: high impedance), so they are inverted
  -- here as Xilinx's processing_system7 wrapper does (docs/pl/top.md, ../shared/FACTS.md)
  -- Bus recovery (docs/camera.md): EMIO GPIO 0 and 1 (GPIO bank 2, bits 0 and 1) also pull SCL and SDA
  -- low when enabled as outputs driving 0 (EMIOGPIOTN is the output enable, as for the I2C pins), an
  -- open-drain wired AND with the controller; both pads are read back on EMIO GPIO 0 and 1.
  gpio_scl_low <= gpio_tn(0) and not gpio_o(0);
  gpio_sda_low <= gpio_tn(1) and not gpio_o(1);
  scl_t <= not scl_tn and not gpio_scl_low;
  sda_t <= not sda_tn and not gpio_sda_low;
  u_scl : IOBUF port map (I => scl_o and not gpio_scl_low, T => scl_t, O => scl_i, IO => i2c_scl);
  u_sda : IOBUF port map (I => sda_o and not gpio_sda_low, T => sda_t, O => sda_i, IO => i2c_sda);
  gpio_i <= (63 downto 2 => '0') & sda_i & scl_i;

  u_bufg_core : BUFG port map (I => fclk_v(0), O => clk);
  u_bufg_cam  : BUFG port map (I => cl_clk, O => cam_clk);
  aresetn <= fclk_rst_v(0);  -- FCLK_RESET0_N: bt_zed_pl synchronises it into each clock

  u_pl : entity work.bt_zed_pl
    generic map (MAX_W_G => MAX_W_G, MAX_H_G => MAX_H_G, LABELS_G => LABELS_G, JQ_G => JQ_G, FIFO_G => 64,
                 BAYER_G => BAYER_G, PARALLEL_W_G => PARALLEL_W_G, BASE_ADDR_G => 16#43C00000#)
    port map (Clk => clk, Rst_n => aresetn, s_axi_awid => awid, s_axi_awaddr => awaddr,
              s_axi_awlen => "0000" & awlen,
              s_axi_awsize => '0' & awsize, s_axi_awburst => awburst, s_axi_awprot => awprot,
              s_axi_awvalid => awvalid, s_axi_awready => awready, s_axi_wdata => wdata, s_axi_wstrb => wstrb,
              s_axi_wlast => wlast, s_axi_wvalid => wvalid, s_axi_wready => wready, s_axi_bid => bid,
              s_axi_bresp => bresp, s_axi_bvalid => bvalid, s_axi_bready => bready, s_axi_arid => arid,
              s_axi_araddr => araddr, s_axi_arlen => "0000" & arlen, s_axi_arsize => '0' & arsize,
              s_axi_arburst => arburst, s_axi_arprot => arprot, s_axi_arvalid => arvalid,
              s_axi_arready => arready, s_axi_rid => rid, s_axi_rdata => rdata, s_axi_rresp => rresp,
              s_axi_rlast => rlast, s_axi_rvalid => rvalid, s_axi_rready => rready, Cam_Clk => cam_clk, Cam_Fval => cl_fval, Cam_Lval => cl_lval,
              Cam_Dval => cl_dval, Cam_Data => cl_data, Irq_Region => irq_region, Irq_Frame => irq_frame,
              Led => led);

  irq(0) <= irq_region;  -- IRQ_F2P[0]: GIC ID 61
  irq(1) <= irq_frame;   -- IRQ_F2P[1]: GIC ID 62
end architecture;
