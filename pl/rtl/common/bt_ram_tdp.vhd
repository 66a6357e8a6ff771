-- SPDX-License-Identifier: MIT
-- bt_ram_tdp: true dual-port RAM, both ports read and write, one clock.
-- Both ports live in one clocked process so that GHDL infers one RAM with two
-- write ports (a shared variable written from two processes crashes GHDL 2.0's
-- synthesis). A port that writes shows the written word on its own read
-- output (write first: the form Xilinx and ECP5 block RAMs both map).
-- A port may not read (or write) the address the other port writes in the same
-- clock: block RAMs return undefined data there, so the synthesized memory is
-- declared free of that case (no read-write check) and simulation stops on it.
-- MONITOR_G (simulation builds of the netlist, e.g. Verilator) adds the same check
-- as logic: Hazard is high in the clock after such an access. The synthesized
-- build (MONITOR_G false) has no such logic; Hazard reads 0.
-- Doc: docs/pl/common.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_ram_tdp is
  generic (
    WIDTH_G : positive := 8;
    DEPTH_G : positive := 16;
    MONITOR_G : boolean := false
  );
  port (
    Clk    : in  std_logic;
    A_Addr : in  natural range 0 to DEPTH_G - 1;
    A_We   : in  std_logic;
    A_Wr   : in  std_logic_vector(WIDTH_G - 1 downto 0);
    A_Rd   : out std_logic_vector(WIDTH_G - 1 downto 0);
    B_Addr : in  natural range 0 to DEPTH_G - 1;
    B_We   : in  std_logic;
    B_Wr   : in  std_logic_vector(WIDTH_G - 1 downto 0);
    B_Rd   : out std_logic_vector(WIDTH_G - 1 downto 0);
    Hazard : out std_logic := '0'
  );
end entity;

architecture rtl of bt_ram_tdp is
  type mem_t is array (0 to DEPTH_G - 1) of std_logic_vector(WIDTH_G - 1 downto 0);
  signal mem : mem_t := (others => (others => '0'));
begin
  p_ram : process (Clk)
  begin
    if rising_edge(Clk) then
      if A_We = '1' then
        mem(A_Addr) <= A_Wr;
        A_Rd <= A_Wr;
      else
        A_Rd <= mem(A_Addr);
      end if;
      if B_We = '1' then
        mem(B_Addr) <= B_Wr;
        B_Rd <= B_Wr;
      else
        B_Rd <= mem(B_Addr);
      end if;
    end if;
  end process;

  g_monitor : if MONITOR_G generate
    p_monitor : process (Clk)
    begin
      if rising_edge(Clk) then
        if (A_We = '1' or B_We = '1') and A_Addr = B_Addr then
          Hazard <= '1';
        else
          Hazard <= '0';
        end if;
      end if;
    end process;
  else generate
    Hazard <= '0';
  end generate;

  -- pragma translate_off
  p_collision : process (Clk)
  begin
    if rising_edge(Clk) then
      assert not ((A_We = '1' or B_We = '1') and A_Addr = B_Addr)
        report "bt_ram_tdp: both ports access address " & integer'image(A_Addr) & " while one writes it (" & mem'path_name & ")"
        severity failure;
    end if;
  end process;
  -- pragma translate_on
end architecture;
