-- SPDX-License-Identifier: MIT
-- bt_fifo: synchronous first-word-fall-through FIFO on an inferred block RAM.
-- Out_Data is valid while Out_Valid = '1'; Out_Pop takes the head. A push is
-- seen at the output two clocks later when the FIFO was empty. In_Push while
-- In_Full = '1' is ignored (the caller raises its overflow flag). Level counts
-- every entry, the output register included.
-- Doc: docs/pl/common.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_fifo is
  generic (
    WIDTH_G : positive := 8;
    DEPTH_G : positive := 16
  );
  port (
    Clk       : in  std_logic;
    Rst       : in  std_logic;
    In_Push   : in  std_logic;
    In_Data   : in  std_logic_vector(WIDTH_G - 1 downto 0);
    In_Full   : out std_logic;
    Out_Valid : out std_logic;
    Out_Data  : out std_logic_vector(WIDTH_G - 1 downto 0);
    Out_Pop   : in  std_logic;
    Level     : out unsigned(15 downto 0)
  );
end entity;

architecture rtl of bt_fifo is
  type mem_t is array (0 to DEPTH_G - 1) of std_logic_vector(WIDTH_G - 1 downto 0);
  signal mem       : mem_t := (others => (others => '0'));
  signal wr_ptr    : natural range 0 to DEPTH_G - 1 := 0;
  signal rd_ptr    : natural range 0 to DEPTH_G - 1 := 0;
  signal mem_count : natural range 0 to DEPTH_G := 0;
  signal out_v     : std_logic := '0';
  signal out_d     : std_logic_vector(WIDTH_G - 1 downto 0) := (others => '0');
  signal level_i   : natural range 0 to DEPTH_G + 1 := 0;
  signal full_i    : std_logic;
  signal push, pop, load : std_logic;
begin
  assert DEPTH_G < 65535 report "bt_fifo: DEPTH_G must be below 65535" severity failure;

  level_i <= mem_count + 1 when out_v = '1' else mem_count;
  -- level_i >= DEPTH_G without the adder (the count's next value depends on push: one carry chain, not
  -- three, on the count's own loop)
  full_i  <= '1' when mem_count >= DEPTH_G or (mem_count = DEPTH_G - 1 and out_v = '1') else '0';
  push    <= In_Push and not full_i;
  pop     <= Out_Pop and out_v;
  load    <= '1' when (out_v = '0' or pop = '1') and mem_count > 0 else '0';

  p_mem : process (Clk)
  begin
    if rising_edge(Clk) then
      if push = '1' then
        mem(wr_ptr) <= In_Data;
      end if;
      if load = '1' then
        out_d <= mem(rd_ptr);
      end if;
    end if;
  end process;

  p_ctrl : process (Clk)
    variable cnt : natural range 0 to DEPTH_G;
  begin
    if rising_edge(Clk) then
      cnt := mem_count;
      if push = '1' and load = '0' then
        cnt := mem_count + 1;
      elsif push = '0' and load = '1' then
        cnt := mem_count - 1;
      end if;
      if push = '1' then
        if wr_ptr = DEPTH_G - 1 then wr_ptr <= 0; else wr_ptr <= wr_ptr + 1; end if;
      end if;
      if load = '1' then
        if rd_ptr = DEPTH_G - 1 then rd_ptr <= 0; else rd_ptr <= rd_ptr + 1; end if;
        out_v  <= '1';
      elsif pop = '1' then
        out_v <= '0';
      end if;
      mem_count <= cnt;
      if Rst = '1' then
        wr_ptr    <= 0;
        rd_ptr    <= 0;
        mem_count <= 0;
        out_v     <= '0';
      end if;
    end if;
  end process;

  In_Full   <= full_i;
  Out_Valid <= out_v;
  Out_Data  <= out_d;
  Level     <= to_unsigned(level_i, 16);
end architecture;
