-- SPDX-License-Identifier: MIT
-- bt_axi3_lite: an AXI3 slave port (the PS7's general-purpose master, UG585
-- ch. 5: IDs, bursts of 1 to 16 beats, narrow transfers with byte strobes) in
-- front of an AXI4-Lite slave. Bursts are served beat by beat: every beat of a
-- burst becomes one AXI4-Lite access at the beat's address (INCR, FIXED and
-- WRAP as AMBA AXI3 defines them; the reserved burst type is taken as INCR),
-- word-aligned, with the beat's WSTRB. A write burst gets one response after
-- its last beat (AWLEN + 1 beats counted; WLAST is not needed for that), the
-- worst of its beats' responses; a read burst returns every beat with its own
-- response and RLAST on the last. One transaction at a time, reads and writes
-- taking turns when both wait; IDs are returned with the response. So a
-- burst (LDM/STM, LDRD/STRD, memcpy_fromio, a numpy read of a mapped window)
-- never hangs the bus and a burst of writes to a pop register pops once per
-- beat. WID is not looked at: the PS7's GP ports do not interleave writes.
-- Doc: docs/pl/axi.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity bt_axi3_lite is
  generic (
    ID_W_G   : positive := 12;  -- M_AXI_GP ID width of the PS7
    ADDR_W_G : positive := 32
  );
  port (
    Clk           : in  std_logic;
    Rst           : in  std_logic;  -- synchronous, active high
    -- AXI3 slave
    s_awid        : in  std_logic_vector(ID_W_G - 1 downto 0);
    s_awaddr      : in  std_logic_vector(ADDR_W_G - 1 downto 0);
    s_awlen       : in  std_logic_vector(7 downto 0);  -- AXI3: 4 bits, zero-extended
    s_awsize      : in  std_logic_vector(2 downto 0);
    s_awburst     : in  std_logic_vector(1 downto 0);
    s_awprot      : in  std_logic_vector(2 downto 0);
    s_awvalid     : in  std_logic;
    s_awready     : out std_logic;
    s_wdata       : in  std_logic_vector(31 downto 0);
    s_wstrb       : in  std_logic_vector(3 downto 0);
    s_wlast       : in  std_logic;
    s_wvalid      : in  std_logic;
    s_wready      : out std_logic;
    s_bid         : out std_logic_vector(ID_W_G - 1 downto 0);
    s_bresp       : out std_logic_vector(1 downto 0);
    s_bvalid      : out std_logic;
    s_bready      : in  std_logic;
    s_arid        : in  std_logic_vector(ID_W_G - 1 downto 0);
    s_araddr      : in  std_logic_vector(ADDR_W_G - 1 downto 0);
    s_arlen       : in  std_logic_vector(7 downto 0);
    s_arsize      : in  std_logic_vector(2 downto 0);
    s_arburst     : in  std_logic_vector(1 downto 0);
    s_arprot      : in  std_logic_vector(2 downto 0);
    s_arvalid     : in  std_logic;
    s_arready     : out std_logic;
    s_rid         : out std_logic_vector(ID_W_G - 1 downto 0);
    s_rdata       : out std_logic_vector(31 downto 0);
    s_rresp       : out std_logic_vector(1 downto 0);
    s_rlast       : out std_logic;
    s_rvalid      : out std_logic;
    s_rready      : in  std_logic;
    -- AXI4-Lite master
    m_awaddr      : out std_logic_vector(ADDR_W_G - 1 downto 0);
    m_awprot      : out std_logic_vector(2 downto 0);
    m_awvalid     : out std_logic;
    m_awready     : in  std_logic;
    m_wdata       : out std_logic_vector(31 downto 0);
    m_wstrb       : out std_logic_vector(3 downto 0);
    m_wvalid      : out std_logic;
    m_wready      : in  std_logic;
    m_bresp       : in  std_logic_vector(1 downto 0);
    m_bvalid      : in  std_logic;
    m_bready      : out std_logic;
    m_araddr      : out std_logic_vector(ADDR_W_G - 1 downto 0);
    m_arprot      : out std_logic_vector(2 downto 0);
    m_arvalid     : out std_logic;
    m_arready     : in  std_logic;
    m_rdata       : in  std_logic_vector(31 downto 0);
    m_rresp       : in  std_logic_vector(1 downto 0);
    m_rvalid      : in  std_logic;
    m_rready      : out std_logic
  );
end entity;

architecture rtl of bt_axi3_lite is
  type state_t is (IDLE, W_DATA, W_LITE, W_RESP, R_LITE, R_DATA);
  signal state : state_t := IDLE;
  signal id : std_logic_vector(ID_W_G - 1 downto 0) := (others => '0');
  signal addr : unsigned(ADDR_W_G - 1 downto 0) := (others => '0');
  signal beats : unsigned(7 downto 0) := (others => '0');  -- beats still to come after this one
  signal size : unsigned(2 downto 0) := (others => '0');
  signal burst : std_logic_vector(1 downto 0) := "01";
  signal wrap_mask : unsigned(ADDR_W_G - 1 downto 0) := (others => '0');
  signal prot : std_logic_vector(2 downto 0) := (others => '0');
  signal resp : std_logic_vector(1 downto 0) := "00";
  signal data : std_logic_vector(31 downto 0) := (others => '0');
  signal strb : std_logic_vector(3 downto 0) := (others => '0');
  signal aw_v, w_v, ar_v, b_v, r_v, last_write : std_logic := '0';
  signal r_resp : std_logic_vector(1 downto 0) := "00";

  -- the bytes a beat of 2^size bytes spans, minus one: the step of the address
  function step(sz : unsigned(2 downto 0)) return unsigned is
  begin
    return shift_left(to_unsigned(1, ADDR_W_G), to_integer(sz));
  end function;

  -- AMBA AXI3: a WRAP burst wraps at (length x bytes per beat), lengths 2, 4, 8, 16
  function wrap_of(len : std_logic_vector(7 downto 0); sz : std_logic_vector(2 downto 0)) return unsigned is
  begin
    return shift_left(resize(unsigned(len), ADDR_W_G) + 1, to_integer(unsigned(sz))) - 1;
  end function;

  function next_addr(a : unsigned; b : std_logic_vector(1 downto 0); sz : unsigned(2 downto 0);
                     mask : unsigned) return unsigned is
    variable inc, n : unsigned(ADDR_W_G - 1 downto 0);
  begin
    inc := a + step(sz);
    n := inc;  -- INCR (and the reserved 11)
    if b = "00" then  -- FIXED
      n := a;
    elsif b = "10" then  -- WRAP
      n := (a and not mask) or (inc and mask);
    end if;
    return n;
  end function;

  function worst(a, b : std_logic_vector(1 downto 0)) return std_logic_vector is
  begin
    if unsigned(b) > unsigned(a) then  -- OKAY 00 < EXOKAY 01 < SLVERR 10 < DECERR 11
      return b;
    end if;
    return a;
  end function;
begin
  p_main : process (Clk)
  begin
    if rising_edge(Clk) then
      -- an if-chain, not a case: GHDL 2.0 writes a case on an enumeration without a default, which
      -- Yosys reads as latches (the same in bt_linked_labels)
      if state = IDLE then
        -- reads and writes take turns when both wait
        if s_awvalid = '1' and (s_arvalid = '0' or last_write = '0') then
          id <= s_awid;
          addr <= unsigned(s_awaddr);
          beats <= unsigned(s_awlen);
          size <= unsigned(s_awsize);
          burst <= s_awburst;
          wrap_mask <= wrap_of(s_awlen, s_awsize);
          prot <= s_awprot;
          resp <= "00";
          last_write <= '1';
          state <= W_DATA;
        elsif s_arvalid = '1' then
          id <= s_arid;
          addr <= unsigned(s_araddr);
          beats <= unsigned(s_arlen);
          size <= unsigned(s_arsize);
          burst <= s_arburst;
          wrap_mask <= wrap_of(s_arlen, s_arsize);
          prot <= s_arprot;
          last_write <= '0';
          ar_v <= '1';
          state <= R_LITE;
        end if;

      elsif state = W_DATA then  -- take one beat
        if s_wvalid = '1' then
          data <= s_wdata;
          strb <= s_wstrb;
          aw_v <= '1';
          w_v <= '1';
          state <= W_LITE;
        end if;

      elsif state = W_LITE then  -- the beat as one AXI4-Lite write
        if m_awready = '1' then
          aw_v <= '0';
        end if;
        if m_wready = '1' then
          w_v <= '0';
        end if;
        if m_bvalid = '1' and (aw_v = '0' or m_awready = '1') and (w_v = '0' or m_wready = '1') then
          resp <= worst(resp, m_bresp);
          if beats = 0 then
            b_v <= '1';
            state <= W_RESP;
          else
            beats <= beats - 1;
            addr <= next_addr(addr, burst, size, wrap_mask);
            state <= W_DATA;
          end if;
        end if;

      elsif state = W_RESP then
        if s_bready = '1' then
          b_v <= '0';
          state <= IDLE;
        end if;

      elsif state = R_LITE then  -- the beat as one AXI4-Lite read
        if m_arready = '1' then
          ar_v <= '0';
        end if;
        if m_rvalid = '1' and (ar_v = '0' or m_arready = '1') then
          data <= m_rdata;
          r_resp <= m_rresp;
          r_v <= '1';
          state <= R_DATA;
        end if;

      elsif state = R_DATA then
        if s_rready = '1' then
          r_v <= '0';
          if beats = 0 then
            state <= IDLE;
          else
            beats <= beats - 1;
            addr <= next_addr(addr, burst, size, wrap_mask);
            ar_v <= '1';
            state <= R_LITE;
          end if;
        end if;
      end if;
      if Rst = '1' then
        state <= IDLE;
        aw_v <= '0';
        w_v <= '0';
        ar_v <= '0';
        b_v <= '0';
        r_v <= '0';
        last_write <= '0';
      end if;
    end if;
  end process;

  -- nothing is accepted in reset (an address taken then would be forgotten, and its master hang)
  s_awready <= '1' when Rst = '0' and state = IDLE and s_awvalid = '1' and (s_arvalid = '0' or last_write = '0')
               else '0';
  s_arready <= '1' when Rst = '0' and state = IDLE and s_arvalid = '1' and
                        not (s_awvalid = '1' and last_write = '0') else '0';
  s_wready  <= '1' when Rst = '0' and state = W_DATA else '0';
  s_bid     <= id;
  s_bresp   <= resp;
  s_bvalid  <= b_v;
  s_rid     <= id;
  s_rdata   <= data;
  s_rresp   <= r_resp;
  s_rlast   <= '1' when beats = 0 else '0';
  s_rvalid  <= r_v;

  -- word-aligned: the byte lanes of a narrow beat are its strobes (writes) or the CPU's pick (reads)
  m_awaddr  <= std_logic_vector(addr(ADDR_W_G - 1 downto 2)) & "00";
  m_araddr  <= std_logic_vector(addr(ADDR_W_G - 1 downto 2)) & "00";
  m_awprot  <= prot;
  m_arprot  <= prot;
  m_awvalid <= aw_v;
  m_wvalid  <= w_v;
  m_wdata   <= data;
  m_wstrb   <= strb;
  m_bready  <= '1' when state = W_LITE and (aw_v = '0' or m_awready = '1') and (w_v = '0' or m_wready = '1')
               else '0';
  m_arvalid <= ar_v;
  m_rready  <= '1' when state = R_LITE and (ar_v = '0' or m_arready = '1') else '0';
end architecture;
