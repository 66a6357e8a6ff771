-- SPDX-License-Identifier: MIT
-- bt_parallel_in: a parallel image sensor (MT9V034: D[9:0], MT9P031: D[11:0]; PIXCLK, FRAME_VALID,
-- LINE_VALID, one pixel a clock) packed into the core's beats of three 8-bit pixels (pixel x = 3g + i
-- in bits 8i+7..8i), in the sensor's clock domain, ahead of bt_cdc_fifo. A pixel is the sensor's
-- DATA_W_G bits' top eight. A line whose width is not a multiple of 3 ends with a partial beat (keep
-- "001" or "011") in the clock after LINE_VALID fell, with line and frame valid held for it, so a line
-- needs at least two clocks of LINE_VALID low after it (both sensors give at least 61). Inputs are
-- expected from registers behind the pads (bt_zed_pl); outputs are registers. Synchronous reset.
-- Doc: docs/pl/video.md, docs/camera.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_parallel_in is
  generic (
    DATA_W_G : positive := 10  -- 10 (MT9V034) or 12 (MT9P031); at least 8
  );
  port (
    Clk      : in  std_logic;  -- the sensor's pixel clock
    Rst      : in  std_logic;
    In_Fv    : in  std_logic;
    In_Lv    : in  std_logic;
    In_Data  : in  std_logic_vector(DATA_W_G - 1 downto 0);
    Out_Fv   : out std_logic;
    Out_Lv   : out std_logic;
    Out_Dv   : out std_logic;
    Out_Data : out std_logic_vector(23 downto 0);
    Out_Keep : out std_logic_vector(2 downto 0)
  );
end entity;

architecture rtl of bt_parallel_in is
  signal n : integer range 0 to 2 := 0;           -- pixels of the current beat so far
  signal buf : std_logic_vector(15 downto 0) := (others => '0');
  signal lv_q : std_logic := '0';
  signal o_fv, o_lv, o_dv : std_logic := '0';
  signal o_data : std_logic_vector(23 downto 0) := (others => '0');
  signal o_keep : std_logic_vector(2 downto 0) := "111";
begin
  assert DATA_W_G >= 8 report "bt_parallel_in: DATA_W_G must be at least 8" severity failure;

  p_pack : process (Clk)
    variable px : std_logic_vector(7 downto 0);
  begin
    if rising_edge(Clk) then
      px := In_Data(DATA_W_G - 1 downto DATA_W_G - 8);
      o_dv <= '0';
      if Rst = '1' then
        n <= 0;
        lv_q <= '0';
        o_fv <= '0';
        o_lv <= '0';
      else
        lv_q <= In_Lv;
        o_fv <= In_Fv;
        if In_Lv = '1' then
          o_lv <= '1';
          if n = 0 then
            buf(7 downto 0) <= px;
            n <= 1;
          elsif n = 1 then
            buf(15 downto 8) <= px;
            n <= 2;
          else
            o_data <= px & buf;
            o_keep <= "111";
            o_dv <= '1';
            n <= 0;
          end if;
        elsif lv_q = '1' and n /= 0 then  -- the line ended inside a beat: the partial beat, one clock late
          o_lv <= '1';
          o_fv <= '1';
          o_dv <= '1';
          if n = 1 then
            o_data <= x"0000" & buf(7 downto 0);
            o_keep <= "001";
          else
            o_data <= x"00" & buf;
            o_keep <= "011";
          end if;
          n <= 0;
        else
          o_lv <= '0';
          n <= 0;
        end if;
      end if;
    end if;
  end process;

  Out_Fv <= o_fv;
  Out_Lv <= o_lv;
  Out_Dv <= o_dv;
  Out_Data <= o_data;
  Out_Keep <= o_keep;
end architecture;
