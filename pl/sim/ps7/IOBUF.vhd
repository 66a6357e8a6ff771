-- SPDX-License-Identifier: MIT
-- IOBUF (simulation only): the behaviour of Xilinx's bidirectional buffer as
-- its unisim model and UG953 define it: T = 1 puts the pad in high impedance,
-- T = 0 drives I onto it; O always follows the pad. Never synthesised.
library ieee;
use ieee.std_logic_1164.all;

entity IOBUF is
  port (I : in std_logic; T : in std_logic; O : out std_logic; IO : inout std_logic);
end entity;

architecture sim of IOBUF is
begin
  IO <= I when T = '0' else 'Z' when T = '1' else 'X';
  O <= to_x01(IO);
end architecture;
