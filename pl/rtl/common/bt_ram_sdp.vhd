-- SPDX-License-Identifier: MIT
-- bt_ram_sdp: simple dual-port RAM, one write port, one registered read port
-- (read data one clock after the address; a read of the address written in the
-- same clock returns the old data).
-- Doc: docs/pl/common.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_ram_sdp is
  generic (
    WIDTH_G : positive := 8;
    DEPTH_G : positive := 16
  );
  port (
    Clk     : in  std_logic;
    Wr_En   : in  std_logic;
    Wr_Addr : in  natural range 0 to DEPTH_G - 1;
    Wr_Data : in  std_logic_vector(WIDTH_G - 1 downto 0);
    Rd_Addr : in  natural range 0 to DEPTH_G - 1;
    Rd_Data : out std_logic_vector(WIDTH_G - 1 downto 0)
  );
end entity;

architecture rtl of bt_ram_sdp is
  type mem_t is array (0 to DEPTH_G - 1) of std_logic_vector(WIDTH_G - 1 downto 0);
  signal mem : mem_t := (others => (others => '0'));
begin
  p_ram : process (Clk)
  begin
    if rising_edge(Clk) then
      if Wr_En = '1' then
        mem(Wr_Addr) <= Wr_Data;
      end if;
      Rd_Data <= mem(Rd_Addr);
    end if;
  end process;
end architecture;
