-- SPDX-License-Identifier: MIT
-- bt_test_pattern: a built-in camera for boards without one. Streams frames of
-- SPOTS_G bright squares (SIZE_G x SIZE_G, value 250, on black) that move by a
-- fixed step per frame, three pixels per clock with one clock of line blanking
-- and FRAME_GAP_G clocks between frames. Spot k of frame f sits at
--   x = (11 + 37 k + 3 f) mod (WIDTH_G - SIZE_G),  y = (7 + 23 k + 2 f) mod (HEIGHT_G - SIZE_G)
-- (blobtrack.images.test_pattern computes the same frames), so its regions are known.
-- Doc: docs/pl/video.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_test_pattern is
  generic (
    WIDTH_G     : positive := 255;
    HEIGHT_G    : positive := 256;
    SPOTS_G     : positive := 4;
    SIZE_G      : positive := 6;
    FRAME_GAP_G : positive := 100
  );
  port (
    Clk      : in  std_logic;
    Rst      : in  std_logic;
    Enable   : in  std_logic;
    Out_Fv   : out std_logic;
    Out_Lv   : out std_logic;
    Out_Dv   : out std_logic;
    Out_Data : out std_logic_vector(23 downto 0);
    Out_Keep : out std_logic_vector(2 downto 0)
  );
end entity;

architecture rtl of bt_test_pattern is
  constant BEATS_C : positive := (WIDTH_G + 2) / 3;
  type pos_t is array (0 to SPOTS_G - 1) of natural range 0 to 65535;
  type state_t is (GAP_S, LINE_S, HBLANK_S);
  signal state : state_t := GAP_S;
  signal cnt : natural range 0 to 65535 := 0;
  signal beat, row : natural range 0 to 65535 := 0;
  function start_x return pos_t is
    variable p : pos_t;
  begin
    for k in 0 to SPOTS_G - 1 loop
      p(k) := (11 + 37 * k) mod (WIDTH_G - SIZE_G);
    end loop;
    return p;
  end function;
  function start_y return pos_t is
    variable p : pos_t;
  begin
    for k in 0 to SPOTS_G - 1 loop
      p(k) := (7 + 23 * k) mod (HEIGHT_G - SIZE_G);
    end loop;
    return p;
  end function;
  constant SX0_C : pos_t := start_x;
  constant SY0_C : pos_t := start_y;
  signal sx : pos_t := SX0_C;
  signal sy : pos_t := SY0_C;
  signal fv, lv, dv : std_logic := '0';
  signal data : std_logic_vector(23 downto 0) := (others => '0');
  signal keep : std_logic_vector(2 downto 0) := "111";
begin
  assert WIDTH_G > SIZE_G + 3 and HEIGHT_G > SIZE_G + 2
    report "bt_test_pattern: the spots must fit with room to move" severity failure;

  p_gen : process (Clk)
    variable x : natural;
    variable on_spot : boolean;
  begin
    if rising_edge(Clk) then
      dv <= '0';
      if state = GAP_S then
        fv <= '0';
        lv <= '0';
        if cnt >= FRAME_GAP_G then
          if Enable = '1' then
            state <= LINE_S;
            fv <= '1';
            lv <= '1';
            beat <= 0;
            row <= 0;
          end if;
          cnt <= 0;
        else
          cnt <= cnt + 1;
        end if;
      elsif state = LINE_S then
        lv <= '1';
        dv <= '1';
        for i in 0 to 2 loop
          x := 3 * beat + i;
          on_spot := false;
          for k in 0 to SPOTS_G - 1 loop
            if x >= sx(k) and x < sx(k) + SIZE_G and row >= sy(k) and row < sy(k) + SIZE_G then
              on_spot := true;
            end if;
          end loop;
          if on_spot and x < WIDTH_G then
            data(8 * i + 7 downto 8 * i) <= x"FA";
          else
            data(8 * i + 7 downto 8 * i) <= x"00";
          end if;
          if x < WIDTH_G then keep(i) <= '1'; else keep(i) <= '0'; end if;
        end loop;
        if beat = BEATS_C - 1 then
          state <= HBLANK_S;
        else
          beat <= beat + 1;
        end if;
      else  -- HBLANK_S: one clock
        lv <= '0';
        beat <= 0;
        if row = HEIGHT_G - 1 then
          state <= GAP_S;
          fv <= '0';
          cnt <= 0;
          -- step every spot for the next frame (modulo the free range, without a divider)
          for k in 0 to SPOTS_G - 1 loop
            if sx(k) + 3 >= WIDTH_G - SIZE_G then sx(k) <= sx(k) + 3 - (WIDTH_G - SIZE_G); else sx(k) <= sx(k) + 3; end if;
            if sy(k) + 2 >= HEIGHT_G - SIZE_G then sy(k) <= sy(k) + 2 - (HEIGHT_G - SIZE_G); else sy(k) <= sy(k) + 2; end if;
          end loop;
        else
          row <= row + 1;
          state <= LINE_S;
        end if;
      end if;
      if Rst = '1' then
        state <= GAP_S;
        cnt <= 0;
        sx <= SX0_C;
        sy <= SY0_C;
        fv <= '0';
        lv <= '0';
        dv <= '0';
      end if;
    end if;
  end process;

  Out_Fv   <= fv;
  Out_Lv   <= lv when state /= GAP_S else '0';
  Out_Dv   <= dv;
  Out_Data <= data;
  Out_Keep <= keep;
end architecture;
