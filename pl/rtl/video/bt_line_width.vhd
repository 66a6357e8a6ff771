-- SPDX-License-Identifier: MIT
-- bt_line_width: passes a 3-pixel-per-clock camera stream on, with the pixels
-- of each line beyond Cfg_Width removed: on the beat that reaches the width,
-- keep marks only the pixels up to it; later beats of the line leave with data
-- valid low. Cfg_Width = 0 passes every pixel the camera marks valid. A camera
-- of 752 pixels (3 x 250 + 2) thus ends each line with a beat of two pixels.
-- The width is taken at each line start. One register stage.
-- Doc: docs/pl/video.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_line_width is
  port (
    Clk       : in  std_logic;
    Rst       : in  std_logic;
    Cfg_Width : in  unsigned(15 downto 0);
    In_Fv     : in  std_logic;
    In_Lv     : in  std_logic;
    In_Dv     : in  std_logic;
    In_Data   : in  std_logic_vector(23 downto 0);
    In_Keep   : in  std_logic_vector(2 downto 0);
    Out_Fv    : out std_logic;
    Out_Lv    : out std_logic;
    Out_Dv    : out std_logic;
    Out_Data  : out std_logic_vector(23 downto 0);
    Out_Keep  : out std_logic_vector(2 downto 0)
  );
end entity;

architecture rtl of bt_line_width is
  signal lv_q : std_logic := '0';
  signal width : unsigned(15 downto 0) := (others => '0');
  signal left_px : unsigned(16 downto 0) := (others => '0');  -- pixels still allowed in this line
  signal o_fv, o_lv, o_dv : std_logic := '0';
  signal o_data : std_logic_vector(23 downto 0) := (others => '0');
  signal o_keep : std_logic_vector(2 downto 0) := "111";
begin
  p_main : process (Clk)
    variable left_v : unsigned(16 downto 0);
    variable w_v : unsigned(15 downto 0);
    variable k : std_logic_vector(2 downto 0);
    variable n : natural range 0 to 3;
  begin
    if rising_edge(Clk) then
      lv_q <= In_Lv;
      left_v := left_px;
      w_v := width;
      if In_Lv = '1' and lv_q = '0' then  -- line start: the width of this line
        w_v    := Cfg_Width;
        left_v := resize(Cfg_Width, 17);
      end if;
      width <= w_v;
      k := In_Keep;
      if In_Lv = '1' and In_Dv = '1' and w_v /= 0 then
        n := 0;
        for i in 0 to 2 loop
          if In_Keep(i) = '1' then
            if left_v > n then
              n := n + 1;
            else
              k(i) := '0';
            end if;
          end if;
        end loop;
        left_v := left_v - n;
      end if;
      left_px <= left_v;
      o_fv   <= In_Fv;
      o_lv   <= In_Lv;
      o_dv   <= In_Dv and (k(0) or k(1) or k(2));
      o_data <= In_Data;
      o_keep <= k;
      if In_Dv = '0' then
        o_keep <= In_Keep;
      end if;
      if Rst = '1' then
        lv_q <= '0';
        o_fv <= '0'; o_lv <= '0'; o_dv <= '0';
        left_px <= (others => '0');
        width <= (others => '0');
      end if;
    end if;
  end process;

  Out_Fv   <= o_fv;
  Out_Lv   <= o_lv;
  Out_Dv   <= o_dv;
  Out_Data <= o_data;
  Out_Keep <= o_keep;
end architecture;
