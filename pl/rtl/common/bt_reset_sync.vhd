-- SPDX-License-Identifier: MIT
-- bt_reset_sync: an active-low reset from another clock domain (the PS7's
-- FCLK_RESET0_N, which UG585 drives from the FPGA_RST_CTRL register, not in
-- step with FCLK) turned into a synchronous active-high reset of this clock:
-- STAGES_G registers (ASYNC_REG) sample it, so assertion and release both
-- reach the domain's flip-flops in the same clock, and the reset is held for
-- at least HOLD_G clocks after the input is released. Every register of the
-- domain then sees one clean reset edge, never a release that some of them
-- take a clock later than others.
-- Doc: docs/pl/top.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_reset_sync is
  generic (
    STAGES_G : positive range 2 to 8 := 3;
    HOLD_G   : positive := 4
  );
  port (
    Clk      : in  std_logic;
    Rst_In_n : in  std_logic;  -- asynchronous to Clk
    Rst_Out  : out std_logic   -- synchronous to Clk, active high
  );
end entity;

architecture rtl of bt_reset_sync is
  signal sync : std_logic_vector(STAGES_G - 1 downto 0) := (others => '0');
  signal hold : natural range 0 to HOLD_G := HOLD_G;
  signal rst_q : std_logic := '1';

  attribute ASYNC_REG : string;
  attribute ASYNC_REG of sync : signal is "TRUE";
begin
  p_sync : process (Clk)
  begin
    if rising_edge(Clk) then
      sync <= sync(STAGES_G - 2 downto 0) & Rst_In_n;
      if sync(STAGES_G - 1) = '0' then
        hold <= HOLD_G;
        rst_q <= '1';
      elsif hold /= 0 then
        hold <= hold - 1;
        rst_q <= '1';
      else
        rst_q <= '0';
      end if;
    end if;
  end process;

  Rst_Out <= rst_q;
end architecture;
