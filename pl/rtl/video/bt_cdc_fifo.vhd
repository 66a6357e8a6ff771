-- SPDX-License-Identifier: MIT
-- bt_cdc_fifo: camera clock to core clock (thesis 4.2). A word (frame/line/data
-- valid, 3 pixels, keep) is written on every camera clock with data valid high or
-- with a change of frame or line valid; the core side reads one word per clock
-- while any is there. When empty, it keeps frame and line valid and shows data
-- valid low. Gray-coded pointers cross through two-register synchronizers.
-- Overflow (a camera faster than the core for longer than the FIFO) is sticky;
-- every lost word is also counted, and the count crosses into the core clock
-- Gray-coded (it changes by at most one per camera clock), as Out_Lost.
-- Doc: docs/pl/video.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_cdc_fifo is
  generic (
    DEPTH_LOG2_G : positive := 4  -- 16 entries
  );
  port (
    -- camera domain
    Cam_Clk      : in  std_logic;
    Cam_Rst      : in  std_logic;
    Cam_Fv       : in  std_logic;
    Cam_Lv       : in  std_logic;
    Cam_Dv       : in  std_logic;
    Cam_Data     : in  std_logic_vector(23 downto 0);
    Cam_Keep     : in  std_logic_vector(2 downto 0);
    Cam_Overflow : out std_logic;
    -- core domain
    Clk          : in  std_logic;
    Rst          : in  std_logic;
    Out_Fv       : out std_logic;
    Out_Lv       : out std_logic;
    Out_Dv       : out std_logic;
    Out_Data     : out std_logic_vector(23 downto 0);
    Out_Keep     : out std_logic_vector(2 downto 0);
    Out_Lost     : out unsigned(15 downto 0)  -- camera words lost, modulo 2^16
  );
end entity;

architecture rtl of bt_cdc_fifo is
  constant N_C : positive := 2 ** DEPTH_LOG2_G;
  subtype ptr_t is unsigned(DEPTH_LOG2_G downto 0);
  type mem_t is array (0 to N_C - 1) of std_logic_vector(29 downto 0);
  signal mem : mem_t := (others => (others => '0'));
  signal wptr, wptr_gray, rptr, rptr_gray : ptr_t := (others => '0');
  signal rgray_w1, rgray_w2, wgray_r1, wgray_r2 : ptr_t := (others => '0');
  signal fv_q, lv_q, ovf : std_logic := '0';
  signal o_fv, o_lv, o_dv : std_logic := '0';
  signal o_data : std_logic_vector(23 downto 0) := (others => '0');
  signal o_keep : std_logic_vector(2 downto 0) := "111";
  signal rd_word : std_logic_vector(29 downto 0);
  subtype cnt_t is unsigned(15 downto 0);
  signal lost, lost_gray, lgray_r1, lgray_r2, lost_r : cnt_t := (others => '0');

  attribute ASYNC_REG : string;
  attribute ASYNC_REG of rgray_w1, rgray_w2, wgray_r1, wgray_r2, lgray_r1, lgray_r2 : signal is "TRUE";

  function to_gray(b : unsigned) return unsigned is
  begin
    return b xor shift_right(b, 1);
  end function;

  function from_gray(g : cnt_t) return cnt_t is
    variable b : cnt_t;
  begin
    b(15) := g(15);
    for i in 14 downto 0 loop
      b(i) := b(i + 1) xor g(i);
    end loop;
    return b;
  end function;
begin
  -- write side (camera clock)
  p_write : process (Cam_Clk)
    variable push : std_logic;
    variable full : boolean;
  begin
    if rising_edge(Cam_Clk) then
      rgray_w1 <= rptr_gray;
      rgray_w2 <= rgray_w1;
      push := Cam_Dv or (Cam_Fv xor fv_q) or (Cam_Lv xor lv_q);
      -- full when the pointers differ in the top two Gray bits only
      full := wptr_gray = (not rgray_w2(DEPTH_LOG2_G downto DEPTH_LOG2_G - 1)
                           & rgray_w2(DEPTH_LOG2_G - 2 downto 0));
      fv_q <= Cam_Fv;
      lv_q <= Cam_Lv;
      if push = '1' then
        if full then
          ovf <= '1';
          lost <= lost + 1;
          lost_gray <= to_gray(lost + 1);
        else
          mem(to_integer(wptr(DEPTH_LOG2_G - 1 downto 0))) <= Cam_Fv & Cam_Lv & Cam_Dv & Cam_Keep & Cam_Data;
          wptr <= wptr + 1;
          wptr_gray <= to_gray(wptr + 1);
        end if;
      end if;
      if Cam_Rst = '1' then
        wptr <= (others => '0');
        wptr_gray <= (others => '0');
        fv_q <= '0';
        lv_q <= '0';
        ovf <= '0';
        lost <= (others => '0');
        lost_gray <= (others => '0');
      end if;
    end if;
  end process;

  rd_word <= mem(to_integer(rptr(DEPTH_LOG2_G - 1 downto 0)));

  -- read side (core clock)
  p_read : process (Clk)
  begin
    if rising_edge(Clk) then
      wgray_r1 <= wptr_gray;
      wgray_r2 <= wgray_r1;
      lgray_r1 <= lost_gray;
      lgray_r2 <= lgray_r1;
      lost_r   <= from_gray(lgray_r2);
      if rptr_gray /= wgray_r2 then
        o_fv   <= rd_word(29);
        o_lv   <= rd_word(28);
        o_dv   <= rd_word(27);
        o_keep <= rd_word(26 downto 24);
        o_data <= rd_word(23 downto 0);
        rptr <= rptr + 1;
        rptr_gray <= to_gray(rptr + 1);
      else
        o_dv <= '0';  -- no word: a pause, frame and line valid stay
      end if;
      if Rst = '1' then
        rptr <= (others => '0');
        rptr_gray <= (others => '0');
        o_fv <= '0';
        o_lv <= '0';
        o_dv <= '0';
      end if;
    end if;
  end process;

  Cam_Overflow <= ovf;
  Out_Fv   <= o_fv;
  Out_Lv   <= o_lv;
  Out_Dv   <= o_dv;
  Out_Data <= o_data;
  Out_Keep <= o_keep;
  Out_Lost <= lost_r;
end architecture;
