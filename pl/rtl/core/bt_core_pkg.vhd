-- SPDX-License-Identifier: MIT
-- bt_core_pkg: types and functions shared by the labelling core.
-- Feature records carry every raw feature as a 64-bit unsigned value; the
-- feature RAM stores them packed with the widths of thesis equations 3.11-3.23
-- (bt_feat_widths), so no stored sum can overflow for an image up to the
-- maximum size. x-y is kept biased by (MaxHeight-1) inside the core so that all
-- fields are unsigned; the merge side removes the bias at the output (feat_output).
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

package bt_core_pkg is

  constant FW_C : natural := 64;  -- width of one field in a feature record
  constant FEAT_MAX_BITS_C : natural := 17 * FW_C;
  subtype field_t is unsigned(FW_C - 1 downto 0);

  type feat_t is record
    count   : field_t;
    min_x   : field_t;
    max_x   : field_t;
    min_y   : field_t;
    max_y   : field_t;
    sum_x   : field_t;
    sum_y   : field_t;
    sum_xx  : field_t;
    sum_yy  : field_t;
    sum_xy  : field_t;
    sum_w   : field_t;
    sum_wx  : field_t;
    sum_wy  : field_t;
    min_xpy : field_t;
    max_xpy : field_t;
    min_xmy : field_t;  -- biased by MaxHeight-1 inside the core
    max_xmy : field_t;
  end record;

  -- which optional feature groups are built (count and bounding box always are)
  type feat_enable_t is record
    cog      : boolean;  -- sum_x, sum_y
    weighted : boolean;  -- sum_w, sum_wx, sum_wy
    octagon  : boolean;  -- min/max of x+y and x-y
    moments  : boolean;  -- sum_xx, sum_yy, sum_xy
  end record;
  constant FEAT_ALL_C    : feat_enable_t := (true, true, true, true);

  type feat_widths_t is record
    count, x, y, sum_x, sum_y, sum_xx, sum_yy, sum_xy, sum_w, sum_wx, sum_wy, xpy, xmy : natural;
  end record;

  -- number of bits that hold the value n (n >= 0): ceil(log2(n+1))
  function bits_for(n : natural) return natural;
  function bits_for_u(n : unsigned) return natural;
  function maximum(a, b : integer) return integer;
  -- the RAM address of label l, of labels 0..labels: the low bits_for(labels) bits only, no range
  -- guard (a comparator there sat on the slowest paths); a label above labels breaks an invariant,
  -- and simulation stops on the address port's range
  function lab_addr(l : unsigned; labels : natural) return natural;

  -- worst-case sizes (docs/pl/core.md, "Worst-case sizes"): after the closing, runs in a line are
  -- separated by at least two background pixels, so a line of max_w pixels holds at most
  -- ceil(max_w / 3) runs. Labels: those with a run in the last two rows, plus the finished ones
  -- waiting for the equivalence unit: a row finishes at most one label a clock and the unit removes
  -- a one-label region every two clocks, so half a row's runs; join queue: one row's joins and
  -- new-label notices.
  function runs_bound(max_w : positive) return positive;
  function labels_bound(max_w : positive) return positive;
  function join_bound(max_w : positive) return positive;
  -- the default sizes, the bounds rounded up to full block-RAM depths: labels so that the finished
  -- and round-robin queues (labels + FRAMES_G frame markers) fill 2^k - 1 entries, 2^k - 1 joins
  constant FRAMES_DEFAULT_C : positive := 16;  -- bt_core's FRAMES_G default
  function labels_for(max_w : positive) return positive;
  function join_for(max_w : positive) return positive;
  -- the one-copy build's command queue (bt_merge_deferred): a row's runs, rounded up to a power of
  -- two, at least 128 (a row without free clocks for the merge side fills it, a row of teeth beside the
  -- removals of the row before; a queue with fewer than 32 free entries holds operations back)
  function cmdq_depth(max_w : positive) return positive;

  function feat_widths(max_w, max_h : positive; en : feat_enable_t) return feat_widths_t;
  function feat_bits(wd : feat_widths_t) return natural;
  -- feat_pack returns FEAT_MAX_BITS_C bits; the record is in the low feat_bits(wd) of them
  function feat_pack(f : feat_t; wd : feat_widths_t) return std_logic_vector;
  function feat_unpack(v : std_logic_vector; wd : feat_widths_t) return feat_t;
  -- union of two regions' features
  function feat_merge(a, b : feat_t) return feat_t;
  -- keep only the significant bits of every unsigned field (x-y fields are left as they are), so
  -- that synthesis sees the upper bits as constants and removes their logic
  function feat_trim(f : feat_t; wd : feat_widths_t) return feat_t;
  -- a record as it leaves the core: x-y without its bias (two's complement; 0 when the octagon is not
  -- built), trimmed (bt_merge_features, bt_merge_deferred)
  function feat_output(f : feat_t; wd : feat_widths_t; max_h : positive) return feat_t;

  constant FEAT_ZERO_C : feat_t := (others => (others => '0'));

  -- per-frame status, as reported with the frame-done strobe
  type frame_flags_t is record
    pool_exhausted  : std_logic;  -- a new label was needed, none was free: pixels lost
    join_overflow   : std_logic;  -- the join queue was full: an entry was lost
    too_large       : std_logic;  -- pixels beyond MaxWidth or rows beyond MaxHeight were ignored
    truncated       : std_logic;  -- frame valid fell inside a line
    line_length     : std_logic;  -- lines of unequal length
    no_lines        : std_logic;  -- frame valid without any line
    merged          : std_logic;  -- too many frames in flight: this frame's status includes earlier ones
  end record;
  constant FLAGS_NONE_C : frame_flags_t := (others => '0');

  subtype label_t is unsigned(15 downto 0);  -- labels 1..L, 0 = none (synthesis trims unused bits)
  subtype coord_t is unsigned(15 downto 0);
  type w3_t is array (0 to 2) of unsigned(7 downto 0);

  -- one pipeline slot: a group of 3 pixels and/or a line-end / frame-end event
  type slot_t is record
    gvalid  : std_logic;                     -- carries a group
    lend    : std_logic;                     -- the line ends with (after) this slot
    fend    : std_logic;                     -- the frame ends with (after) this slot
    f       : std_logic_vector(2 downto 0);  -- foreground (features count these)
    c       : std_logic_vector(2 downto 0);  -- connectivity after the closing
    w       : w3_t;                          -- pixel weights
    g       : coord_t;                       -- group index in the row (x = 3g + i)
    y       : coord_t;                       -- row in the frame
    lab     : label_t;                       -- first-pass label (0 = none)
    is_new  : std_logic;                     -- label newly taken from the pool
    tracked : std_logic;                     -- with fend: the frame gets a frame-done strobe
    flags   : frame_flags_t;                 -- with fend: the frame's status flags
  end record;
  constant SLOT_NONE_C : slot_t := (gvalid => '0', lend => '0', fend => '0', f => "000", c => "000",
                                    w => (others => (others => '0')), g => (others => '0'),
                                    y => (others => '0'), lab => (others => '0'), is_new => '0',
                                    tracked => '0', flags => FLAGS_NONE_C);


  -- commands from bt_linked_labels to bt_merge_features / bt_merge_deferred; MC_ADD_S (the one-copy
  -- build's only): the label's record plus buffer A, into the label (a STORE_B and a MERGE in one)
  type mcmd_t is (MC_NONE_S, MC_STORE_A_S, MC_STORE_B_S, MC_MERGE_S, MC_SEND_S, MC_MERGE_SEND_S, MC_FRAME_S,
                  MC_ADD_S);
  -- a command as 3 bits (the one-copy build queues its commands in a block RAM)
  function mcmd_pack(c : mcmd_t) return std_logic_vector;
  function mcmd_unpack(v : std_logic_vector(2 downto 0)) return mcmd_t;

  -- states of the equivalence handling (thesis figure 3.8)
  type ll_state_t is (STARTUP_S, IDLE_S, CHECK_JOIN_S, CHECK_MASTERS_S, CHECK_MASTER_FLAGS_S, JOIN_FIN_MASTERS_S,
                      CORRECT_MASTERS_S, UPDATE_MASTERS_S, CORRECT_LAST_CHILD_S, GET_FINISHED_S,
                      CHECK_FINISHED_S, CHECK_MASTER_FIN_S, CLOSE_GAP_S, CLEAR_ELEMENT_S, REPLACE_MASTER_S,
                      ACC_SET_S, ACC_STORE_A_S, ACC_STORE_B_S, ACC_MERGE_S,
                      -- a chain of singleton labels joined into one set (bt_linked_labels: fastJoin)
                      FAST_JOIN_S, FAST_FLUSH_S);

  -- observation of the equivalence handling for the testbench checkers (left open in synthesis)
  type ll_debug_t is record
    state      : ll_state_t;
    dispatch   : std_logic;   -- an operation ends in this clock (the disjoint set is between operations)
    alloc      : std_logic;   -- the first pass takes alloc_lab from the pool
    alloc_lab  : label_t;
    rel        : std_logic;   -- rel_lab goes back to the pool
    rel_lab    : label_t;
    a_we, b_we : std_logic;   -- disjoint-set RAM writes
    a_addr, b_addr : label_t;
    a_nxt, a_prv, a_mst, b_nxt, b_prv, b_mst : label_t;
    a_fin, b_fin : std_logic;
    in_use     : unsigned(15 downto 0);
  end record;


  -- what the pre-processing saw of a frame, reported with its frame-done strobe
  type frame_info_t is record
    width     : unsigned(15 downto 0);  -- pixels of its first line (saturating)
    height    : unsigned(15 downto 0);  -- lines (saturating)
    cyc_start : unsigned(31 downto 0);  -- In_Cycle when frame valid rose
    cyc_last  : unsigned(31 downto 0);  -- In_Cycle of its last data beat (frame start when it had none)
  end record;
  constant FRAME_INFO_NONE_C : frame_info_t := (others => (others => '0'));
  function info_pack(a : frame_info_t) return std_logic_vector;
  function info_unpack(v : std_logic_vector(95 downto 0)) return frame_info_t;

  -- what the core reports with each frame-done strobe
  type frame_status_t is record
    info       : frame_info_t;
    regions    : unsigned(31 downto 0);  -- regions that passed the filter
    dropped    : unsigned(31 downto 0);  -- regions the filter suppressed
    flags      : frame_flags_t;
    max_join   : unsigned(15 downto 0);  -- peak occupancies since the previous frame-done strobe
    max_fin    : unsigned(15 downto 0);
    max_rr     : unsigned(15 downto 0);
    max_labels : unsigned(15 downto 0);
  end record;

  -- filter configuration of one frame
  type filter_cfg_t is record
    min_count, max_count : unsigned(31 downto 0);
    x0, y0, x1, y1       : unsigned(15 downto 0);
  end record;
  function cfg_pack(c : filter_cfg_t) return std_logic_vector;
  function cfg_unpack(v : std_logic_vector(127 downto 0)) return filter_cfg_t;

  function flags_or(a, b : frame_flags_t) return frame_flags_t;
  function flags_any_overflow(a : frame_flags_t) return std_logic;
  function flags_pack(a : frame_flags_t) return std_logic_vector;
  function flags_unpack(v : std_logic_vector(6 downto 0)) return frame_flags_t;

end package;

package body bt_core_pkg is

  function bits_for(n : natural) return natural is
    variable b : natural := 0;
    variable v : natural := n;
  begin
    while v > 0 loop
      b := b + 1;
      v := v / 2;
    end loop;
    return b;
  end function;

  function lab_addr(l : unsigned; labels : natural) return natural is
    alias ll : unsigned(l'length - 1 downto 0) is l;
  begin
    if bits_for(labels) = 0 then
      return 0;
    end if;
    return to_integer(ll(bits_for(labels) - 1 downto 0));
  end function;

  function runs_bound(max_w : positive) return positive is
  begin
    return (max_w + 2) / 3;
  end function;

  function labels_bound(max_w : positive) return positive is
  begin
    return 2 * runs_bound(max_w) + (runs_bound(max_w) + 1) / 2;
  end function;

  function join_bound(max_w : positive) return positive is
  begin
    return runs_bound(max_w);
  end function;

  function labels_for(max_w : positive) return positive is
  begin
    return 2 ** bits_for(labels_bound(max_w) + FRAMES_DEFAULT_C) - 1 - FRAMES_DEFAULT_C;
  end function;

  function join_for(max_w : positive) return positive is
  begin
    return 2 ** bits_for(join_bound(max_w)) - 1;
  end function;

  function cmdq_depth(max_w : positive) return positive is
  begin
    return 2 ** bits_for(maximum(runs_bound(max_w), 127));  -- at least 128 (above; docs/pl/core.md)
  end function;

  function bits_for_u(n : unsigned) return natural is
    alias nn : unsigned(n'length - 1 downto 0) is n;
  begin
    for i in nn'high downto 0 loop
      if nn(i) = '1' then
        return i + 1;
      end if;
    end loop;
    return 0;
  end function;

  function maximum(a, b : integer) return integer is
  begin
    if a > b then
      return a;
    end if;
    return b;
  end function;

  -- unsigned division by a small constant, by shift and subtract (elaboration time only)
  function udiv(u : unsigned; d : positive) return unsigned is
    alias uu : unsigned(u'length - 1 downto 0) is u;
    variable q : unsigned(u'length - 1 downto 0) := (others => '0');
    variable r : unsigned(u'length downto 0) := (others => '0');
    constant dd : unsigned(u'length downto 0) := to_unsigned(d, u'length + 1);
  begin
    for i in uu'high downto 0 loop
      r := r(r'high - 1 downto 0) & uu(i);
      if r >= dd then
        r := r - dd;
        q(i) := '1';
      end if;
    end loop;
    return q;
  end function;

  function feat_widths(max_w, max_h : positive; en : feat_enable_t) return feat_widths_t is
    variable r       : feat_widths_t;
    constant mw      : unsigned(31 downto 0) := to_unsigned(max_w, 32);
    constant mh      : unsigned(31 downto 0) := to_unsigned(max_h, 32);
    constant mw1     : unsigned(31 downto 0) := to_unsigned(max_w - 1, 32);
    constant mh1     : unsigned(31 downto 0) := to_unsigned(max_h - 1, 32);
    constant tri_x   : unsigned(63 downto 0) := shift_right(mw * mw1, 1);   -- sum of x over one row
    constant tri_y   : unsigned(63 downto 0) := shift_right(mh * mh1, 1);   -- sum of y over one column
    -- sum of x^2 over one row: (mw-1) mw (2mw-1) / 6
    constant sq_x    : unsigned(95 downto 0) := udiv(mw1 * mw * (mw + mw1), 6);
    constant sq_y    : unsigned(95 downto 0) := udiv(mh1 * mh * (mh + mh1), 6);
    constant vmax    : unsigned(31 downto 0) := to_unsigned(255, 32);
  begin
    r.count  := bits_for_u(mw * mh);                               -- (3.11)
    r.x      := bits_for(max_w - 1);                               -- (3.12)
    r.y      := bits_for(max_h - 1);                               -- (3.13)
    r.sum_x  := 0; r.sum_y := 0; r.sum_xx := 0; r.sum_yy := 0; r.sum_xy := 0;
    r.sum_w  := 0; r.sum_wx := 0; r.sum_wy := 0; r.xpy := 0; r.xmy := 0;
    if en.cog then
      r.sum_x := bits_for_u(mh * tri_x);                           -- (3.14)
      r.sum_y := bits_for_u(mw * tri_y);                           -- (3.15)
    end if;
    if en.moments then
      r.sum_xx := bits_for_u(mh * sq_x);                           -- (3.16)
      r.sum_yy := bits_for_u(mw * sq_y);                           -- (3.17)
      r.sum_xy := bits_for_u(tri_x * tri_y);                       -- (3.18)
    end if;
    if en.weighted then
      r.sum_wx := bits_for_u(vmax * mh * tri_x);                   -- (3.19)
      r.sum_wy := bits_for_u(vmax * mw * tri_y);                   -- (3.20)
      r.sum_w  := bits_for_u(vmax * mw * mh);                      -- (3.21)
    end if;
    if en.octagon then
      r.xpy := bits_for(max_w + max_h - 2);                        -- (3.22)
      r.xmy := bits_for(max_w + max_h - 2);                        -- (3.23), biased to be unsigned
    end if;
    return r;
  end function;

  function feat_bits(wd : feat_widths_t) return natural is
  begin
    return wd.count + 2 * wd.x + 2 * wd.y + wd.sum_x + wd.sum_y + wd.sum_xx + wd.sum_yy + wd.sum_xy
           + wd.sum_w + wd.sum_wx + wd.sum_wy + 2 * wd.xpy + 2 * wd.xmy;
  end function;

  function feat_pack(f : feat_t; wd : feat_widths_t) return std_logic_vector is
    variable v : std_logic_vector(FEAT_MAX_BITS_C - 1 downto 0) := (others => '0');
    variable p : natural := 0;
    procedure put(x : field_t; w : natural) is
    begin
      if w > 0 then
        v(p + w - 1 downto p) := std_logic_vector(x(w - 1 downto 0));
        p := p + w;
      end if;
    end procedure;
  begin
    put(f.count, wd.count);
    put(f.min_x, wd.x); put(f.max_x, wd.x);
    put(f.min_y, wd.y); put(f.max_y, wd.y);
    put(f.sum_x, wd.sum_x); put(f.sum_y, wd.sum_y);
    put(f.sum_xx, wd.sum_xx); put(f.sum_yy, wd.sum_yy); put(f.sum_xy, wd.sum_xy);
    put(f.sum_w, wd.sum_w); put(f.sum_wx, wd.sum_wx); put(f.sum_wy, wd.sum_wy);
    put(f.min_xpy, wd.xpy); put(f.max_xpy, wd.xpy);
    put(f.min_xmy, wd.xmy); put(f.max_xmy, wd.xmy);
    return v;  -- the packed record is in bits feat_bits(wd)-1 downto 0
  end function;

  function feat_unpack(v : std_logic_vector; wd : feat_widths_t) return feat_t is
    variable vv : std_logic_vector(FEAT_MAX_BITS_C - 1 downto 0) := (others => '0');
    variable f : feat_t := FEAT_ZERO_C;
    variable p : natural := 0;
    alias vin : std_logic_vector(v'length - 1 downto 0) is v;
    procedure get(w : natural; r : out field_t) is
    begin
      r := (others => '0');
      if w > 0 then
        r(w - 1 downto 0) := unsigned(vv(p + w - 1 downto p));
        p := p + w;
      end if;
    end procedure;
  begin
    vv(v'length - 1 downto 0) := vin;
    get(wd.count, f.count);
    get(wd.x, f.min_x); get(wd.x, f.max_x);
    get(wd.y, f.min_y); get(wd.y, f.max_y);
    get(wd.sum_x, f.sum_x); get(wd.sum_y, f.sum_y);
    get(wd.sum_xx, f.sum_xx); get(wd.sum_yy, f.sum_yy); get(wd.sum_xy, f.sum_xy);
    get(wd.sum_w, f.sum_w); get(wd.sum_wx, f.sum_wx); get(wd.sum_wy, f.sum_wy);
    get(wd.xpy, f.min_xpy); get(wd.xpy, f.max_xpy);
    get(wd.xmy, f.min_xmy); get(wd.xmy, f.max_xmy);
    return f;
  end function;

  function umin(a, b : field_t) return field_t is
  begin
    if a < b then
      return a;
    end if;
    return b;
  end function;

  function umax(a, b : field_t) return field_t is
  begin
    if a > b then
      return a;
    end if;
    return b;
  end function;

  function feat_merge(a, b : feat_t) return feat_t is
    variable r : feat_t;
  begin
    r.count   := a.count + b.count;
    r.min_x   := umin(a.min_x, b.min_x);
    r.max_x   := umax(a.max_x, b.max_x);
    r.min_y   := umin(a.min_y, b.min_y);
    r.max_y   := umax(a.max_y, b.max_y);
    r.sum_x   := a.sum_x + b.sum_x;
    r.sum_y   := a.sum_y + b.sum_y;
    r.sum_xx  := a.sum_xx + b.sum_xx;
    r.sum_yy  := a.sum_yy + b.sum_yy;
    r.sum_xy  := a.sum_xy + b.sum_xy;
    r.sum_w   := a.sum_w + b.sum_w;
    r.sum_wx  := a.sum_wx + b.sum_wx;
    r.sum_wy  := a.sum_wy + b.sum_wy;
    r.min_xpy := umin(a.min_xpy, b.min_xpy);
    r.max_xpy := umax(a.max_xpy, b.max_xpy);
    r.min_xmy := umin(a.min_xmy, b.min_xmy);
    r.max_xmy := umax(a.max_xmy, b.max_xmy);
    return r;
  end function;

  function feat_trim(f : feat_t; wd : feat_widths_t) return feat_t is
    variable r : feat_t := f;
    function t(x : field_t; w : natural) return field_t is
      variable y : field_t := (others => '0');
    begin
      if w > 0 then
        y(w - 1 downto 0) := x(w - 1 downto 0);
      end if;
      return y;
    end function;
  begin
    r.count := t(f.count, wd.count);
    r.min_x := t(f.min_x, wd.x); r.max_x := t(f.max_x, wd.x);
    r.min_y := t(f.min_y, wd.y); r.max_y := t(f.max_y, wd.y);
    r.sum_x := t(f.sum_x, wd.sum_x); r.sum_y := t(f.sum_y, wd.sum_y);
    r.sum_xx := t(f.sum_xx, wd.sum_xx); r.sum_yy := t(f.sum_yy, wd.sum_yy); r.sum_xy := t(f.sum_xy, wd.sum_xy);
    r.sum_w := t(f.sum_w, wd.sum_w); r.sum_wx := t(f.sum_wx, wd.sum_wx); r.sum_wy := t(f.sum_wy, wd.sum_wy);
    r.min_xpy := t(f.min_xpy, wd.xpy); r.max_xpy := t(f.max_xpy, wd.xpy);
    return r;
  end function;

  function flags_or(a, b : frame_flags_t) return frame_flags_t is
  begin
    return (pool_exhausted => a.pool_exhausted or b.pool_exhausted,
            join_overflow  => a.join_overflow or b.join_overflow,
            too_large      => a.too_large or b.too_large,
            truncated      => a.truncated or b.truncated,
            line_length    => a.line_length or b.line_length,
            no_lines       => a.no_lines or b.no_lines,
            merged         => a.merged or b.merged);
  end function;

  function flags_any_overflow(a : frame_flags_t) return std_logic is
  begin
    return a.pool_exhausted or a.join_overflow;
  end function;

  function flags_pack(a : frame_flags_t) return std_logic_vector is
  begin
    return a.merged & a.no_lines & a.line_length & a.truncated & a.too_large & a.join_overflow & a.pool_exhausted;
  end function;

  function flags_unpack(v : std_logic_vector(6 downto 0)) return frame_flags_t is
  begin
    return (pool_exhausted => v(0), join_overflow => v(1), too_large => v(2), truncated => v(3),
            line_length => v(4), no_lines => v(5), merged => v(6));
  end function;

  function info_pack(a : frame_info_t) return std_logic_vector is
  begin
    return std_logic_vector(a.width) & std_logic_vector(a.height) & std_logic_vector(a.cyc_start)
           & std_logic_vector(a.cyc_last);
  end function;

  function info_unpack(v : std_logic_vector(95 downto 0)) return frame_info_t is
  begin
    return (width => unsigned(v(95 downto 80)), height => unsigned(v(79 downto 64)),
            cyc_start => unsigned(v(63 downto 32)), cyc_last => unsigned(v(31 downto 0)));
  end function;

  function cfg_pack(c : filter_cfg_t) return std_logic_vector is
  begin
    return std_logic_vector(c.min_count) & std_logic_vector(c.max_count) & std_logic_vector(c.x0)
           & std_logic_vector(c.y0) & std_logic_vector(c.x1) & std_logic_vector(c.y1);
  end function;

  function cfg_unpack(v : std_logic_vector(127 downto 0)) return filter_cfg_t is
  begin
    return (min_count => unsigned(v(127 downto 96)), max_count => unsigned(v(95 downto 64)),
            x0 => unsigned(v(63 downto 48)), y0 => unsigned(v(47 downto 32)),
            x1 => unsigned(v(31 downto 16)), y1 => unsigned(v(15 downto 0)));
  end function;

  function mcmd_pack(c : mcmd_t) return std_logic_vector is
  begin
    -- an if-chain: GHDL 2.0 writes a case on an enumeration without a default
    if c = MC_STORE_A_S then return "001";
    elsif c = MC_STORE_B_S then return "010";
    elsif c = MC_MERGE_S then return "011";
    elsif c = MC_SEND_S then return "100";
    elsif c = MC_MERGE_SEND_S then return "101";
    elsif c = MC_FRAME_S then return "110";
    elsif c = MC_ADD_S then return "111";
    end if;
    return "000";
  end function;

  function mcmd_unpack(v : std_logic_vector(2 downto 0)) return mcmd_t is
  begin
    if v = "001" then return MC_STORE_A_S;
    elsif v = "010" then return MC_STORE_B_S;
    elsif v = "011" then return MC_MERGE_S;
    elsif v = "100" then return MC_SEND_S;
    elsif v = "101" then return MC_MERGE_SEND_S;
    elsif v = "110" then return MC_FRAME_S;
    elsif v = "111" then return MC_ADD_S;
    end if;
    return MC_NONE_S;
  end function;

  function feat_output(f : feat_t; wd : feat_widths_t; max_h : positive) return feat_t is
    constant XB_C : positive := bits_for(4 * (max_h + 65535));  -- covers every biased x-y
    variable r : feat_t := f;
  begin
    -- in integer arithmetic (x-y fits easily; GHDL 2.0 writes a 64-bit constant operand of a
    -- subtraction as a Verilog string literal, which is a different number)
    if wd.xmy > 0 then
      r.min_xmy := unsigned(to_signed(to_integer(f.min_xmy(XB_C - 1 downto 0)) - (max_h - 1), FW_C));
      r.max_xmy := unsigned(to_signed(to_integer(f.max_xmy(XB_C - 1 downto 0)) - (max_h - 1), FW_C));
    else
      r.min_xmy := (others => '0');
      r.max_xmy := (others => '0');
    end if;
    return feat_trim(r, wd);
  end function;

end package body;
