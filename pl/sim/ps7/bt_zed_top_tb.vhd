-- SPDX-License-Identifier: MIT
-- bt_zed_top_tb: bt_zed_top as the board sees it, for cocotb. The PS7 model's
-- wires (bt_ps7_bfm_pkg) become ports: FCLK0, FCLK_RESET0_N, the AXI3 master
-- M_AXI_GP0 (prefix m_axi_, as cocotbext-axi names a bus), the EMIO pins of
-- I2C0 and CAN0. The I2C pads carry a pull-up resistor (a weak 'H') and a
-- device that can pull them low; scl_pad/sda_pad show the resolved level.
-- Never synthesised (pl/sim/).
library ieee;
use ieee.std_logic_1164.all;
use work.bt_ps7_bfm_pkg.all;

entity bt_zed_top_tb is
  generic (MAX_W_G : positive := 30; MAX_H_G : positive := 20);
  port (
    fclk, fclk_resetn : in std_logic;
    aclk : out std_logic;  -- MAXIGP0ACLK as the PS7 receives it: its AXI port runs on this clock
    m_axi_awid : in std_logic_vector(11 downto 0); m_axi_awaddr : in std_logic_vector(31 downto 0);
    m_axi_awlen : in std_logic_vector(7 downto 0); m_axi_awsize : in std_logic_vector(2 downto 0);
    m_axi_awburst : in std_logic_vector(1 downto 0); m_axi_awprot : in std_logic_vector(2 downto 0);
    m_axi_awvalid : in std_logic; m_axi_awready : out std_logic;
    m_axi_wdata : in std_logic_vector(31 downto 0); m_axi_wstrb : in std_logic_vector(3 downto 0);
    m_axi_wlast : in std_logic; m_axi_wvalid : in std_logic; m_axi_wready : out std_logic;
    m_axi_bid : out std_logic_vector(11 downto 0); m_axi_bresp : out std_logic_vector(1 downto 0);
    m_axi_bvalid : out std_logic; m_axi_bready : in std_logic;
    m_axi_arid : in std_logic_vector(11 downto 0); m_axi_araddr : in std_logic_vector(31 downto 0);
    m_axi_arlen : in std_logic_vector(7 downto 0); m_axi_arsize : in std_logic_vector(2 downto 0);
    m_axi_arburst : in std_logic_vector(1 downto 0); m_axi_arprot : in std_logic_vector(2 downto 0);
    m_axi_arvalid : in std_logic; m_axi_arready : out std_logic;
    m_axi_rid : out std_logic_vector(11 downto 0); m_axi_rdata : out std_logic_vector(31 downto 0);
    m_axi_rresp : out std_logic_vector(1 downto 0); m_axi_rlast : out std_logic; m_axi_rvalid : out std_logic;
    m_axi_rready : in std_logic;
    irq : out std_logic_vector(19 downto 0);
    scl_o, scl_tn, sda_o, sda_tn : in std_logic;   -- the I2C controller's EMIO outputs
    scl_i, sda_i : out std_logic;                  -- what the controller reads back
    dev_scl_low, dev_sda_low : in std_logic;       -- a device on the bus pulling a line low
    gpio_o, gpio_tn : in std_logic_vector(1 downto 0);  -- EMIO GPIO 0 and 1 (bus recovery)
    gpio_i : out std_logic_vector(1 downto 0);
    scl_pad, sda_pad : out std_logic;              -- the level on the pads
    can_tx_ps : in std_logic; can_rx_ps : out std_logic; can_tx : out std_logic; can_rx : in std_logic;
    cl_clk, cl_fval, cl_lval, cl_dval : in std_logic; cl_data : in std_logic_vector(23 downto 0);
    led : out std_logic_vector(1 downto 0)
  );
end entity;

architecture sim of bt_zed_top_tb is
  signal scl, sda : std_logic;
begin
  ps_fclk <= fclk;
  ps_fclk_resetn <= fclk_resetn;
  ps_awid <= m_axi_awid; ps_awaddr <= m_axi_awaddr; ps_awlen <= m_axi_awlen(3 downto 0);
  ps_awsize <= m_axi_awsize(1 downto 0); ps_awburst <= m_axi_awburst; ps_awprot <= m_axi_awprot;
  ps_awvalid <= m_axi_awvalid; ps_wdata <= m_axi_wdata; ps_wstrb <= m_axi_wstrb; ps_wlast <= m_axi_wlast;
  ps_wid <= m_axi_awid; ps_wvalid <= m_axi_wvalid; ps_bready <= m_axi_bready;
  ps_arid <= m_axi_arid; ps_araddr <= m_axi_araddr; ps_arlen <= m_axi_arlen(3 downto 0);
  ps_arsize <= m_axi_arsize(1 downto 0); ps_arburst <= m_axi_arburst; ps_arprot <= m_axi_arprot;
  ps_arvalid <= m_axi_arvalid; ps_rready <= m_axi_rready;
  m_axi_awready <= ps_awready; m_axi_wready <= ps_wready; m_axi_bid <= ps_bid; m_axi_bresp <= ps_bresp;
  m_axi_bvalid <= ps_bvalid; m_axi_arready <= ps_arready; m_axi_rid <= ps_rid; m_axi_rdata <= ps_rdata;
  m_axi_rresp <= ps_rresp; m_axi_rlast <= ps_rlast; m_axi_rvalid <= ps_rvalid;
  irq <= ps_irq;
  aclk <= ps_aclk;
  ps_scl_o <= scl_o; ps_scl_tn <= scl_tn; ps_sda_o <= sda_o; ps_sda_tn <= sda_tn;
  scl_i <= ps_scl_i; sda_i <= ps_sda_i;
  ps_gpio_o <= (63 downto 2 => '0') & gpio_o; ps_gpio_tn <= (63 downto 2 => '0') & gpio_tn;
  gpio_i <= ps_gpio_i(1 downto 0);
  ps_can_tx <= can_tx_ps; can_rx_ps <= ps_can_rx;

  -- the board: pull-up resistors and a device on the I2C pads
  scl <= 'H';
  sda <= 'H';
  scl <= '0' when dev_scl_low = '1' else 'Z';
  sda <= '0' when dev_sda_low = '1' else 'Z';
  scl_pad <= to_x01(scl);
  sda_pad <= to_x01(sda);

  u_dut : entity work.bt_zed_top
    generic map (MAX_W_G => MAX_W_G, MAX_H_G => MAX_H_G)
    port map (DDR_Addr => open, DDR_BankAddr => open, DDR_CAS_n => open, DDR_CKE => open, DDR_Clk => open,
              DDR_Clk_n => open, DDR_CS_n => open, DDR_DM => open, DDR_DQ => open, DDR_DQS => open,
              DDR_DQS_n => open, DDR_DRSTB => open, DDR_ODT => open, DDR_RAS_n => open, DDR_VRN => open,
              DDR_VRP => open, DDR_WEB => open, FIXED_IO_MIO => open, FIXED_IO_PS_CLK => open,
              FIXED_IO_PS_PORB => open, FIXED_IO_PS_SRSTB => open,
              cl_clk => cl_clk, cl_fval => cl_fval, cl_lval => cl_lval, cl_dval => cl_dval, cl_data => cl_data,
              can_tx => can_tx, can_rx => can_rx, i2c_scl => scl, i2c_sda => sda, led => led);
end architecture;
