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
  constant XMAX_C : natural := 3 * ((MAX_W_G + 2) / 3);
  subtype xi_t is natural range 0 to XMAX_C;
  subtype yi_t is natural range 0 to MAX_H_G - 1;

  -- the per-group terms stay below 2^31 for images up to 16384 x 16384, so they are computed
  -- as integers (exact widths in synthesis, fast in simulation) and widened at the end
  type s1_t is record
    slot   : slot_t;
    n      : natural range 0 to 3;
    si     : natural range 0 to 3;    -- sum of indices
    sii    : natural range 0 to 5;    -- sum of squared indices
    sw     : natural range 0 to 765;  -- sum of weights
    siw    : natural range 0 to 1275; -- sum of index * weight
    fmin, fmax : natural range 0 to 2;
    x0     : xi_t;
    y      : yi_t;
  end record;
  type s2_t is record
    s1     : s1_t;
    x0x0   : natural range 0 to XMAX_C * XMAX_C;
    yy     : natural range 0 to (MAX_H_G - 1) * (MAX_H_G - 1);
    x0y    : natural range 0 to XMAX_C * (MAX_H_G - 1);
    x0w    : natural range 0 to XMAX_C * 765;
    yw     : natural range 0 to (MAX_H_G - 1) * 765;
  end record;
  constant S1_INIT_C : s1_t := (SLOT_NONE_C, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  constant S2_INIT_C : s2_t := (S1_INIT_C, 0, 0, 0, 0, 0);
  signal r1 : s1_t := S1_INIT_C;
  signal r2 : s2_t := S2_INIT_C;
  signal r3_slot : slot_t := SLOT_NONE_C;
  signal r3_feat : feat_t := FEAT_ZERO_C;

  function f64(i : natural) return field_t is
  begin
    return to_unsigned(i, FW_C);
  end function;

  -- k * v for k in 0..3 with adders (a multiplier here would cost a DSP slice each)
  function times3(k : natural; v : natural) return natural is
  begin
    if k = 1 then
      return v;
    elsif k = 2 then
      return v + v;
    elsif k = 3 then
      return v + v + v;
    end if;
    return 0;
  end function;
begin
  assert MAX_W_G <= 16384 and MAX_H_G <= 16384
    report "bt_calc_features: MAX_W_G and MAX_H_G must be at most 16384" severity failure;

  p_reg : process (Clk)
    variable b    : s1_t;
    variable f    : feat_t;
    variable minx, maxx : natural;
    variable wi   : natural range 0 to 255;
  begin
    if rising_edge(Clk) then
      -- stage A: basics of the group
      b := S1_INIT_C;
      b.slot := In_Slot;
      for i in 0 to 2 loop
        wi := to_integer(In_Slot.w(i));
        if In_Slot.f(i) = '1' then
          b.n   := b.n + 1;
          b.si  := b.si + i;
          b.sii := b.sii + i * i;
          b.sw  := b.sw + wi;
          b.siw := b.siw + i * wi;
        end if;
      end loop;
      for i in 2 downto 0 loop
        if In_Slot.f(i) = '1' then b.fmin := i; end if;
      end loop;
      for i in 0 to 2 loop
        if In_Slot.f(i) = '1' then b.fmax := i; end if;
      end loop;
      -- (bt_preproc never emits a group beyond the maximum size; the clamps only bound the ranges)
      if to_integer(In_Slot.g(GB_C - 1 downto 0)) < (MAX_W_G + 2) / 3 then
        b.x0 := 3 * to_integer(In_Slot.g(GB_C - 1 downto 0));
      end if;
      if to_integer(In_Slot.y(YB_C - 1 downto 0)) < MAX_H_G then
        b.y := to_integer(In_Slot.y(YB_C - 1 downto 0));
      end if;
      r1 <= b;

      -- stage B: products
      r2.s1   <= r1;
      r2.x0x0 <= r1.x0 * r1.x0;
      r2.yy   <= r1.y * r1.y;
      r2.x0y  <= r1.x0 * r1.y;
      r2.x0w  <= r1.x0 * r1.sw;
      r2.yw   <= r1.y * r1.sw;

      -- stage C: the feature record of the group (held while no group passes)
      if r2.s1.slot.gvalid = '1' then
        minx := r2.s1.x0 + r2.s1.fmin;
        maxx := r2.s1.x0 + r2.s1.fmax;
        f.count   := f64(r2.s1.n);
        f.min_x   := f64(minx);
        f.max_x   := f64(maxx);
        f.min_y   := f64(r2.s1.y);
        f.max_y   := f64(r2.s1.y);
        f.sum_x   := f64(times3(r2.s1.n, r2.s1.x0) + r2.s1.si);
        f.sum_y   := f64(times3(r2.s1.n, r2.s1.y));
        f.sum_xx  := f64(times3(r2.s1.n, r2.x0x0) + 2 * times3(r2.s1.si, r2.s1.x0) + r2.s1.sii);
        f.sum_yy  := f64(times3(r2.s1.n, r2.yy));
        f.sum_xy  := f64(times3(r2.s1.n, r2.x0y) + times3(r2.s1.si, r2.s1.y));
        f.sum_w   := f64(r2.s1.sw);
        f.sum_wx  := f64(r2.x0w + r2.s1.siw);
        f.sum_wy  := f64(r2.yw);
        f.min_xpy := f64(minx + r2.s1.y);
        f.max_xpy := f64(maxx + r2.s1.y);
        f.min_xmy := f64(minx + MAX_H_G - 1 - r2.s1.y);
        f.max_xmy := f64(maxx + MAX_H_G - 1 - r2.s1.y);
        r3_feat <= f;
      end if;
      r3_slot <= r2.s1.slot;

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
