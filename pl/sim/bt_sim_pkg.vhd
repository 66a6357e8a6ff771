-- SPDX-License-Identifier: MIT
-- bt_sim_pkg: simulation-only helpers: image loading (binary PGM or the
-- thesis' text format) into memory, and hexadecimal output.
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use std.textio.all;

package bt_sim_pkg is
  type pixels_t is array (natural range <>) of natural range 0 to 255;
  type pixels_ptr is access pixels_t;
  type image_t is record
    width, height : natural;
    px            : pixels_ptr;
  end record;

  procedure load_image(path : in string; img : out image_t);
  function hex(u : unsigned) return string;
  function u2r(u : unsigned) return real;
  function ends_with(s, suffix : string) return boolean;
end package;

package body bt_sim_pkg is
  type char_file_t is file of character;

  function ends_with(s, suffix : string) return boolean is
  begin
    if s'length < suffix'length then
      return false;
    end if;
    return s(s'right - suffix'length + 1 to s'right) = suffix;
  end function;

  function u2r(u : unsigned) return real is
    variable r : real := 0.0;
  begin
    for i in u'high downto u'low loop
      r := r * 2.0;
      if u(i) = '1' then r := r + 1.0; end if;
    end loop;
    return r;
  end function;

  function hex(u : unsigned) return string is
    variable v : unsigned(((u'length + 3) / 4) * 4 - 1 downto 0) := resize(u, ((u'length + 3) / 4) * 4);
  begin
    return to_hstring(std_logic_vector(v));
  end function;

  procedure load_pgm(path : in string; img : out image_t) is
    file f : char_file_t;
    variable st : file_open_status;
    variable c : character;
    variable vals : integer_vector(0 to 2) := (0, 0, 0);
    variable n, k : natural;
    variable in_num, in_comment : boolean := false;
    variable p : pixels_ptr;
  begin
    file_open(st, f, path, read_mode);
    assert st = open_ok report "bt_sim: cannot open image " & path severity failure;
    read(f, c);
    assert c = 'P' report "bt_sim: " & path & " is not a PGM" severity failure;
    read(f, c);
    assert c = '5' report "bt_sim: " & path & " is not a binary PGM (P5)" severity failure;
    k := 0;
    n := 0;
    while k < 3 loop
      assert not endfile(f) report "bt_sim: truncated PGM header in " & path severity failure;
      read(f, c);
      if in_comment then
        if c = LF or c = CR then in_comment := false; end if;
      elsif c = '#' then
        in_comment := true;
      elsif c >= '0' and c <= '9' then
        n := n * 10 + character'pos(c) - character'pos('0');
        in_num := true;
      elsif in_num then
        vals(k) := n;
        k := k + 1;
        n := 0;
        in_num := false;
      end if;
    end loop;
    p := new pixels_t(0 to vals(0) * vals(1) - 1);
    for i in 0 to vals(0) * vals(1) - 1 loop
      assert not endfile(f) report "bt_sim: truncated PGM pixels in " & path severity failure;
      read(f, c);
      p(i) := character'pos(c);
    end loop;
    file_close(f);
    img := (vals(0), vals(1), p);
  end procedure;

  procedure load_text(path : in string; img : out image_t) is
    file f : text;
    variable st : file_open_status;
    variable l : line;
    type rows_t is array (0 to 4095) of line;
    variable rows : rows_t;
    variable h, w : natural := 0;
    variable p : pixels_ptr;
  begin
    file_open(st, f, path, read_mode);
    assert st = open_ok report "bt_sim: cannot open image " & path severity failure;
    while not endfile(f) loop
      readline(f, l);
      if l'length > 0 and l(l'left) /= '#' then
        rows(h) := new string'(l.all);
        h := h + 1;
      end if;
    end loop;
    w := rows(0)'length;
    p := new pixels_t(0 to w * h - 1);
    for y in 0 to h - 1 loop
      assert rows(y)'length = w report "bt_sim: text image rows of unequal length in " & path severity failure;
      for x in 0 to w - 1 loop
        p(y * w + x) := character'pos(rows(y)(rows(y)'left + x)) - character'pos('0');
      end loop;
    end loop;
    img := (w, h, p);
  end procedure;

  procedure load_image(path : in string; img : out image_t) is
  begin
    if ends_with(path, ".txt") then
      load_text(path, img);
    else
      load_pgm(path, img);
    end if;
  end procedure;
end package body;
