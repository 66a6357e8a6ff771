-- SPDX-License-Identifier: MIT
-- bt_calc_features: the raw features of one group of three pixels (thesis 3.4,
-- feature handling). The closing is reverted here: only F-pixels count. Three
-- pipeline stages: per-group basics (count, index sums, weight sums); the five
-- products (x0^2, y^2, x0*y, x0*sum(w), y*sum(w), with x0 = 3g); the record.
-- Sums over the group use x = x0 + i, so only five multipliers are needed:
--   sum_x  = n x0 + S_i            sum_xx = n x0^2 + 2 x0 S_i + S_ii
--   sum_xy = n x0 y + y S_i        sum_wx = x0 S_w + S_iw
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_calc_features is
  generic (
    MAX_W_G : positive := 1023;
    MAX_H_G : positive := 1024
  );
  port (
    Clk      : in  std_logic;
    Rst      : in  std_logic;
    In_Slot  : in  slot_t;
    Out_Slot : out slot_t;
    Out_Feat : out feat_t
  );
end entity;

architecture rtl of bt_calc_features is
  -- coordinates never exceed the maximum size: keep only their significant bits
  constant GB_C : positive := maximum(1, bits_for((MAX_W_G + 2) / 3 - 1));
  constant YB_C : positive := maximum(1, bits_for(MAX_H_G - 1));
  type s1_t is record
    slot   : slot_t;
    n      : unsigned(1 downto 0);
    si     : unsigned(1 downto 0);   -- sum of indices (0..3)
    sii    : unsigned(2 downto 0);   -- sum of squared indices (0..5)
    sw     : unsigned(9 downto 0);   -- sum of weights
    siw    : unsigned(10 downto 0);  -- sum of index * weight
    fmin, fmax : unsigned(1 downto 0);
    x0     : unsigned(17 downto 0);
  end record;
  type s2_t is record
    s1     : s1_t;
    x0x0   : unsigned(35 downto 0);
    yy     : unsigned(31 downto 0);
    x0y    : unsigned(33 downto 0);
    x0w    : unsigned(27 downto 0);
    yw     : unsigned(25 downto 0);
  end record;
  constant S1_INIT_C : s1_t := (SLOT_NONE_C, "00", "00", "000", (others => '0'), (others => '0'), "00", "00",
                                (others => '0'));
  constant S2_INIT_C : s2_t := (S1_INIT_C, (others => '0'), (others => '0'), (others => '0'), (others => '0'),
                                (others => '0'));
  signal r1 : s1_t := S1_INIT_C;
  signal r2 : s2_t := S2_INIT_C;
  signal r3_slot : slot_t := SLOT_NONE_C;
  signal r3_feat : feat_t := FEAT_ZERO_C;

  function f64(u : unsigned) return field_t is
  begin
    return resize(u, FW_C);
  end function;

  -- n * v for n in 0..3 by shift and add
  function times_n(n : unsigned(1 downto 0); v : field_t) return field_t is
    variable r : field_t := (others => '0');
  begin
    if n(0) = '1' then r := r + v; end if;
    if n(1) = '1' then r := r + shift_left(v, 1); end if;
    return r;
  end function;
begin
  p_reg : process (Clk)
    variable b    : s1_t;
    variable f    : feat_t;
    variable x0f, yf, minx, maxx : field_t;
    variable bias : field_t;
  begin
    if rising_edge(Clk) then
      -- stage A: basics of the group
      b := S1_INIT_C;
      b.slot := In_Slot;
      b.slot.y := resize(In_Slot.y(YB_C - 1 downto 0), 16);
      b.slot.g := resize(In_Slot.g(GB_C - 1 downto 0), 16);
      for i in 0 to 2 loop
        if In_Slot.f(i) = '1' then
          b.n   := b.n + 1;
          b.si  := b.si + i;
          b.sii := b.sii + i * i;
          b.sw  := b.sw + resize(In_Slot.w(i), 10);
          b.siw := b.siw + resize(In_Slot.w(i) * to_unsigned(i, 2), 11);
        end if;
      end loop;
      for i in 2 downto 0 loop
        if In_Slot.f(i) = '1' then b.fmin := to_unsigned(i, 2); end if;
      end loop;
      for i in 0 to 2 loop
        if In_Slot.f(i) = '1' then b.fmax := to_unsigned(i, 2); end if;
      end loop;
      b.x0 := resize(b.slot.g * 3, 18);
      r1 <= b;

      -- stage B: products
      r2.s1   <= r1;
      r2.x0x0 <= r1.x0 * r1.x0;
      r2.yy   <= r1.slot.y * r1.slot.y;
      r2.x0y  <= r1.x0 * r1.slot.y;
      r2.x0w  <= r1.x0 * r1.sw;
      r2.yw   <= r1.slot.y * r1.sw;

      -- stage C: the feature record of the group
      x0f  := f64(r2.s1.x0);
      yf   := f64(r2.s1.slot.y);
      minx := x0f + r2.s1.fmin;
      maxx := x0f + r2.s1.fmax;
      bias := to_unsigned(MAX_H_G - 1, FW_C);
      f.count   := f64(r2.s1.n);
      f.min_x   := minx;
      f.max_x   := maxx;
      f.min_y   := yf;
      f.max_y   := yf;
      f.sum_x   := times_n(r2.s1.n, x0f) + r2.s1.si;
      f.sum_y   := times_n(r2.s1.n, yf);
      f.sum_xx  := times_n(r2.s1.n, f64(r2.x0x0)) + f64(x0f(FW_C - 3 downto 0) * r2.s1.si & '0') + r2.s1.sii;
      f.sum_yy  := times_n(r2.s1.n, f64(r2.yy));
      f.sum_xy  := times_n(r2.s1.n, f64(r2.x0y)) + times_n(r2.s1.si, yf);
      f.sum_w   := f64(r2.s1.sw);
      f.sum_wx  := f64(r2.x0w) + r2.s1.siw;
      f.sum_wy  := f64(r2.yw);
      f.min_xpy := minx + yf;
      f.max_xpy := maxx + yf;
      f.min_xmy := minx + bias - yf;
      f.max_xmy := maxx + bias - yf;
      r3_slot <= r2.s1.slot;
      r3_feat <= f;

      if Rst = '1' then
        r1 <= S1_INIT_C;
        r2 <= S2_INIT_C;
        r3_slot <= SLOT_NONE_C;
      end if;
    end if;
  end process;

  Out_Slot <= r3_slot;
  Out_Feat <= r3_feat;
end architecture;
