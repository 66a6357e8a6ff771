-- SPDX-License-Identifier: MIT
-- bt_bayer_grey: grey values from a Bayer-mosaic stream, three pixels per clock.
-- Each output pixel (x, y) is computed from the 2x2 window of (x-1..x, y-1..y),
-- which always holds one red, two green and one blue sample:
--   grey = (77 R + 150 (G1 + G2) / 2 + 29 B) / 256      (thesis equation 4.2)
-- The first row and the first column have no complete window and are output as 0.
-- The stream timing is kept: one clock of latency, same valid signals.
-- Doc: docs/pl/video.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_bayer_grey is
  generic (
    MAX_W_G    : positive := 1023;
    RED_X_G    : natural range 0 to 1 := 0;  -- position of red in the 2x2 pattern (RGGB: 0, 0)
    RED_Y_G    : natural range 0 to 1 := 0
  );
  port (
    Clk      : in  std_logic;
    Rst      : in  std_logic;
    Enable   : in  std_logic;  -- '0': pass the pixels through
    In_Fv    : in  std_logic;
    In_Lv    : in  std_logic;
    In_Dv    : in  std_logic;
    In_Data  : in  std_logic_vector(23 downto 0);
    In_Keep  : in  std_logic_vector(2 downto 0);
    Out_Fv   : out std_logic;
    Out_Lv   : out std_logic;
    Out_Dv   : out std_logic;
    Out_Data : out std_logic_vector(23 downto 0);
    Out_Keep : out std_logic_vector(2 downto 0)
  );
end entity;

architecture rtl of bt_bayer_grey is
  constant G_C : positive := (MAX_W_G + 2) / 3;
  type line_t is array (0 to G_C - 1) of std_logic_vector(23 downto 0);
  signal line_buf : line_t := (others => (others => '0'));
  signal g : natural range 0 to G_C := 0;
  signal y : natural range 0 to 65535 := 0;
  signal lv_q : std_logic := '0';
  signal prev_cur, prev_up : std_logic_vector(7 downto 0) := (others => '0');  -- pixel 3g-1 of this row / row above
  signal up_word : std_logic_vector(23 downto 0);
  signal o_fv, o_lv, o_dv : std_logic := '0';
  signal o_data : std_logic_vector(23 downto 0) := (others => '0');
  signal o_keep : std_logic_vector(2 downto 0) := "111";

  -- colour of sample (x, y): 0 red, 1 green, 2 blue
  function colour(x, yy : natural) return natural is
  begin
    if (x mod 2 = RED_X_G) and (yy mod 2 = RED_Y_G) then
      return 0;
    elsif (x mod 2 /= RED_X_G) and (yy mod 2 /= RED_Y_G) then
      return 2;
    end if;
    return 1;
  end function;
begin
  up_word <= line_buf(g) when g < G_C else (others => '0');

  p_main : process (Clk)
    type px4_t is array (0 to 3) of natural range 0 to 255;
    variable cur, up : px4_t;  -- index 0: pixel 3g-1, 1..3: pixels 3g..3g+2
    variable r, gs, b : natural range 0 to 510;
    variable acc : natural range 0 to 65535;
    variable res : std_logic_vector(23 downto 0);
    variable x, xl, yu : natural;
  begin
    if rising_edge(Clk) then
      o_fv <= In_Fv;
      o_lv <= In_Lv;
      o_dv <= In_Dv;
      o_keep <= In_Keep;
      lv_q <= In_Lv;
      if In_Lv = '0' and lv_q = '1' then
        if y < 65535 then y <= y + 1; end if;
        g <= 0;
      end if;
      if In_Fv = '0' then
        y <= 0;
        g <= 0;
      end if;
      if In_Dv = '1' and In_Lv = '1' and In_Fv = '1' and g < G_C then
        for i in 0 to 2 loop
          cur(i + 1) := to_integer(unsigned(In_Data(8 * i + 7 downto 8 * i)));
          up(i + 1) := to_integer(unsigned(up_word(8 * i + 7 downto 8 * i)));
        end loop;
        cur(0) := to_integer(unsigned(prev_cur));
        up(0) := to_integer(unsigned(prev_up));
        for i in 0 to 2 loop
          x := 3 * g + i;
          r := 0; gs := 0; b := 0;
          -- the four samples of the window, each by the colour of its true position
          for k in 0 to 3 loop
            if k = 0 then acc := up(i); xl := x + 1; yu := y + 1;  -- (x-1, y-1), shifted by one to stay natural
            elsif k = 1 then acc := up(i + 1); xl := x + 2; yu := y + 1;
            elsif k = 2 then acc := cur(i); xl := x + 1; yu := y + 2;
            else acc := cur(i + 1); xl := x + 2; yu := y + 2;
            end if;
            if colour(xl, yu) = 0 then
              r := acc;
            elsif colour(xl, yu) = 2 then
              b := acc;
            else
              gs := gs + acc;
            end if;
          end loop;
          -- 150 * (G1 + G2) / 2 = 75 * (G1 + G2)
          if x = 0 or y = 0 then
            res(8 * i + 7 downto 8 * i) := (others => '0');
          else
            acc := 77 * r + 75 * gs + 29 * b;  -- at most 65280: the grey value is bits 15..8
            res(8 * i + 7 downto 8 * i) := std_logic_vector(to_unsigned(acc, 16)(15 downto 8));
          end if;
        end loop;
        line_buf(g) <= In_Data;
        prev_cur <= In_Data(23 downto 16);
        prev_up <= up_word(23 downto 16);
        g <= g + 1;
        if Enable = '1' then
          o_data <= res;
        else
          o_data <= In_Data;
        end if;
      end if;
      if Rst = '1' then
        y <= 0;
        g <= 0;
        o_fv <= '0';
        o_lv <= '0';
        o_dv <= '0';
      end if;
    end if;
  end process;

  Out_Fv   <= o_fv;
  Out_Lv   <= o_lv;
  Out_Dv   <= o_dv;
  Out_Data <= o_data;
  Out_Keep <= o_keep;
end architecture;
