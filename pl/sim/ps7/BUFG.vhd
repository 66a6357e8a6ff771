-- SPDX-License-Identifier: MIT
-- BUFG (simulation only): Xilinx's global clock buffer, O = I. Never synthesised.
library ieee;
use ieee.std_logic_1164.all;

entity BUFG is
  port (I : in std_logic; O : out std_logic);
end entity;

architecture sim of BUFG is
begin
  O <= I;
end architecture;
