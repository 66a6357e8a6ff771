-- SPDX-License-Identifier: MIT
-- PS7 (simulation only): stands in for Xilinx's Zynq-7000 processing system
-- primitive with the ports bt_zed_top uses, and passes them to the testbench
-- through bt_ps7_bfm_pkg. FCLKCLK(0) and FCLKRESETN(0) come from the
-- testbench (FCLK0, FCLK_RESET0_N), the other clocks stay low and their
-- resets asserted. Never synthesised (pl/sim/).
library ieee;
use ieee.std_logic_1164.all;
use work.bt_ps7_bfm_pkg.all;

entity PS7 is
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
end entity;

architecture bfm of PS7 is
begin
  FCLKCLK <= "000" & ps_fclk;
  FCLKRESETN <= "000" & ps_fclk_resetn;
  MAXIGP0ARADDR <= ps_araddr; MAXIGP0ARID <= ps_arid; MAXIGP0ARLEN <= ps_arlen; MAXIGP0ARSIZE <= ps_arsize;
  MAXIGP0ARBURST <= ps_arburst; MAXIGP0ARPROT <= ps_arprot; MAXIGP0ARVALID <= ps_arvalid;
  MAXIGP0RREADY <= ps_rready;
  MAXIGP0AWADDR <= ps_awaddr; MAXIGP0AWID <= ps_awid; MAXIGP0AWLEN <= ps_awlen; MAXIGP0AWSIZE <= ps_awsize;
  MAXIGP0AWBURST <= ps_awburst; MAXIGP0AWPROT <= ps_awprot; MAXIGP0AWVALID <= ps_awvalid;
  MAXIGP0WDATA <= ps_wdata; MAXIGP0WSTRB <= ps_wstrb; MAXIGP0WLAST <= ps_wlast; MAXIGP0WID <= ps_wid;
  MAXIGP0WVALID <= ps_wvalid; MAXIGP0BREADY <= ps_bready;
  EMIOCAN0PHYTX <= ps_can_tx;
  EMIOI2C0SCLO <= ps_scl_o; EMIOI2C0SCLTN <= ps_scl_tn; EMIOI2C0SDAO <= ps_sda_o; EMIOI2C0SDATN <= ps_sda_tn;
  EMIOGPIOO <= ps_gpio_o; EMIOGPIOTN <= ps_gpio_tn;

  ps_aclk <= MAXIGP0ACLK;
  ps_arready <= MAXIGP0ARREADY; ps_rdata <= MAXIGP0RDATA; ps_rid <= MAXIGP0RID; ps_rresp <= MAXIGP0RRESP;
  ps_rlast <= MAXIGP0RLAST; ps_rvalid <= MAXIGP0RVALID; ps_awready <= MAXIGP0AWREADY; ps_wready <= MAXIGP0WREADY;
  ps_bid <= MAXIGP0BID; ps_bresp <= MAXIGP0BRESP; ps_bvalid <= MAXIGP0BVALID;
  ps_irq <= IRQF2P; ps_can_rx <= EMIOCAN0PHYRX; ps_scl_i <= EMIOI2C0SCLI; ps_sda_i <= EMIOI2C0SDAI;
  ps_gpio_i <= EMIOGPIOI;
end architecture;
