-- SPDX-License-Identifier: MIT
-- bt_reset_sync: a reset bridge. An active-low reset from another clock domain
-- (the PS7's FCLK_RESET0_N, which UG585 drives from the FPGA_RST_CTRL
-- register, not in step with FCLK) becomes the synchronous active-high reset
-- of this clock: it is asserted at once (asynchronously, so a domain whose
-- clock has stopped, like a camera that is unplugged, is in reset when its
-- clock comes back) and released through STAGES_G registers (ASYNC_REG), so
-- every register of the domain sees the release in the same clock; the
-- output is held for HOLD_G more clocks. The stages clear asynchronously and
-- take '1' at their input: they are not a shift register Yosys could map to
-- an SRL16E (which a plain chain of registers becomes in synth_xilinx, and
-- which would be a poor synchroniser: docs/pl/gates.md). The one
-- asynchronous reset in the design; everything it drives resets synchronously.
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
  p_sync : process (Clk, Rst_In_n)
  begin
    if Rst_In_n = '0' then
      sync <= (others => '0');
    elsif rising_edge(Clk) then
      sync <= sync(STAGES_G - 2 downto 0) & '1';
    end if;
  end process;

  p_hold : process (Clk)
  begin
    if rising_edge(Clk) then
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
