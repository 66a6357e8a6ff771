// SPDX-License-Identifier: MIT
// bt_twin: the host platform of the digital twin. The firmware's application (ps_baremetal/app,
// the same C sources as the ARM build) runs on the Verilator model of the synthesized bt_axi_blob
// (AXI4-Lite wrapper, result FIFOs, interrupt lines, core): every register access of the
// application is an AXI4-Lite transaction on the netlist, clocked together with the camera stream,
// and the application's interrupt handler runs whenever irq_region is high between clocks.
// The camera model. With --sensor mt9v034|mt9p031 it is the register-level sensor model of
// pl/sim/sensor on the platform's camera I2C bus (docs/camera.md): the application finds it and writes
// its window, exposure and gain through the sensor driver, each transfer taking its time at 400 kHz on
// the twin's clock; the model's registers latch when a frame's last line has been sent (FRAME_VALID
// falling), and the window, the pixel rate (pixel clock / 100 MHz) and the blanking of the next frame
// come from its live registers. Without --sensor it is a camera whose window cannot be set (as a
// CameraLink camera without a control channel): SENSOR_W x SENSOR_H pixels a frame at a pixel rate
// (pixels a clock, at most the core's 3, sent as evenly spaced beats), HBLANK clocks after each line
// and VBLANK clocks after each frame; the application's IP ROI filter selects.
// Driven over stdin/stdout by blobtrack.twin.system, one command a line:
//   camera SENSOR_W SENSOR_H HBLANK VBLANK RATE   the camera without --sensor
//   expose                     the next frame's window: "W x0 y0 x1 y1 clock exposure_ns" (the
//                              sensor's exposure of that frame; 0 without a sensor)
//   frame PATH                 stream a PGM of the latched window's size, then its blanking
//   run N                      N clocks (interrupts served)
//   uart TEXT                  a console line into the application's UART
//   can ID HEXDATA             a CAN frame into the application
//   quit
// With --serve PATH the twin runs no application of its own: it is a UIO device for libblobuio's
// simulation backend (bt_uio_open_sim) on the Unix socket PATH. A client makes two connections:
// the first carries register accesses (9-byte requests 'R'|'W', offset u32, value u32, each
// answered with a u32), the second behaves as /dev/uioN: it delivers a 4-byte event count when
// the IP's irq_region line is high and the interrupt enabled (then disabled, as uio_pdrv_genirq
// does), and a 4-byte 1 written to it re-enables it. After an event the twin's clock stops until
// the client re-enables (its handler's register accesses clock the model), so a daemon on the
// socket sees exactly what the built-in application sees. Unanswered for 10 s: the clock goes on
// and "U twin: ..." says so.
// --exact (the last argument): every clock simulated (see step()).
// Output lines: "C id dlc data" (CAN frames the application sends), "U text" (its console
// output), "D clocks bus_errors skipped" (the command is done; skipped: the clocks step() advanced
// at once).
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "Vbt_twin.h"
#include "Vbt_twin___024root.h"
extern "C" {
#include "bt_regs.h"
}
#include "verilated.h"

extern "C" {
#include "bt_app.h"
#include "bt_sensor_model.h"
}

double sc_time_stamp() { return 0; }

namespace {

struct Beat {
    uint8_t fv, lv, dv;
    uint32_t data, keep;
    uint8_t latch = 0;  // the sensor model's frame end: its registers latch before this beat
};

// the camera's next beats, one a clock: runs of equal beats (a sensor's blanking is thousands)
struct Run {
    Beat b;
    uint64_t n;
};

struct Twin {
    std::unique_ptr<VerilatedContext> ctx{new VerilatedContext};
    std::unique_ptr<Vbt_twin> m{new Vbt_twin(ctx.get())};
    uint64_t clocks = 0;
    std::deque<Run> cam;
    uint64_t cam_beats = 0;  // beats queued in `cam`
    std::deque<uint8_t> uart_in;
    std::deque<bt_can_frame> can_in;
    std::string uart_line;
    bt_app app;
    bool in_irq = false, ready = false;
    int bus_errors = 0;
    // the camera
    uint32_t sensor_w = 0, sensor_h = 0, hblank = 8, vblank = 200;
    double rate = 3.0;  // pixels a clock
    uint32_t latched[4] = {0, 0, 0, 0};  // the window of the frame being read
    // the register-level sensor (--sensor)
    bool has_sensor = false;
    bt_sensor_model sensor{};
    uint32_t pixclk_hz = 0;
    uint64_t exposure_ns = 0;  // the sensor's integration time for the next frame (its latched shutter)
    uint64_t i2c_bits = 0;
    int latches = 0;  // frame ends queued in `cam`
    // idle stretches skipped (see step()); exact: never skip
    bool exact = false;
    uint64_t skipped = 0;
    int64_t cycle_offset = 0;  // the IP's cycle counter minus `clocks` (mod 2^32), read at reset
};

Twin *T;

// AXI4-Lite handshakes seen in the clock that is about to end (sampled after the inputs settled)
struct Handshake {
    bool aw, ar, b, r;
    uint32_t rdata;
    int resp;
} hs;

void tick() {
    Vbt_twin *m = T->m.get();
    if (!T->cam.empty()) {
        const Beat b = T->cam.front().b;
        if (--T->cam.front().n == 0) T->cam.pop_front();
        T->cam_beats--;
        if (b.latch) bt_sm_frame_end(&T->sensor), T->latches--;
        m->cam_fv = b.fv, m->cam_lv = b.lv, m->cam_dv = b.dv, m->cam_data = b.data, m->cam_keep = b.keep;
    } else {
        m->cam_fv = m->cam_lv = m->cam_dv = 0, m->cam_keep = 7;
    }
    m->s_axi_aclk = 0;
    m->eval();  // the inputs of this clock settle: a handshake is valid && ready now, taken at the edge
    hs.aw = m->s_axi_awvalid && m->s_axi_awready;
    hs.ar = m->s_axi_arvalid && m->s_axi_arready;
    hs.b = m->s_axi_bvalid && m->s_axi_bready;
    hs.r = m->s_axi_rvalid && m->s_axi_rready;
    if (hs.r) hs.rdata = m->s_axi_rdata, hs.resp = m->s_axi_rresp;
    if (hs.b) hs.resp = m->s_axi_bresp;
    m->s_axi_aclk = 1;
    m->eval();
    T->clocks++;
    if (m->mon_hazard) {  // the core's checks (MONITOR_G): stop as the GHDL simulation stops
        std::printf("U twin: hazard failure at clock %" PRIu64 " (mon_hazard 0x%x: bit 0 feature RAM, 1 disjoint-set"
                    " RAM, 2 merge timing, 3 label range, 4 a queue that must not fill)\n",
                    T->clocks, (unsigned)m->mon_hazard);
        std::fflush(stdout);
        std::exit(3);
    }
}

// Idle stretches at once. A small window's frame is mostly blanking (a 98 x 98 MT9V034 window: 86 % of
// its 2.6 ms), and a netlist clocked with equal idle inputs, no bus transaction and no interrupt soon
// stops changing, except for the IP's cycle counter and the nets that carry its value (its copies, its
// +1, the result words it is part of). step() checks that on the whole state of the Verilated model
// (three snapshots one clock apart): every 32-bit word either stands still or advances by one a clock
// and holds the cycle counter's value (within a few clocks of it). Then k clocks change nothing but
// those words, by k: step() adds k to them and to the clock, and consumes k idle beats. Anything else
// moving (the core still finishing a row, any other counter) means no skip: the clocks are simulated.
// --exact never skips; tests/twin compares the two runs byte for byte.
constexpr uint64_t kSkipMin = 256;   // shorter idle stretches are simulated
constexpr uint64_t kSkipRetry = 64;  // clocks to simulate after a snapshot found the state moving
constexpr size_t kRootWords = sizeof(Vbt_twin___024root) / 4;

uint32_t root_word(size_t i) {
    uint32_t v;
    std::memcpy(&v, reinterpret_cast<const char *>(T->m->rootp) + 4 * i, 4);
    return v;
}

void set_root_word(size_t i, uint32_t v) { std::memcpy(reinterpret_cast<char *>(T->m->rootp) + 4 * i, &v, 4); }

// the idle beats from the camera's queue front (an empty queue idles for ever)
uint64_t idle_ahead() {
    if (T->cam.empty()) return UINT64_MAX;
    const Beat &b = T->cam.front().b;
    return b.dv || b.latch ? 0 : T->cam.front().n;
}

void drop_beats(uint64_t k) {
    if (T->cam.empty()) return;
    T->cam.front().n -= k, T->cam_beats -= k;
    if (!T->cam.front().n) T->cam.pop_front();
}

// one clock, or (in an idle stretch whose state is a fixed point but for the cycle counter) up to
// `limit` clocks at once; returns the clocks advanced
uint64_t step(uint64_t limit) {
    static uint64_t retry_at = 0;
    static std::vector<uint32_t> s0(kRootWords), s1(kRootWords);
    static std::vector<size_t> moving;
    Vbt_twin *m = T->m.get();
    uint64_t avail = idle_ahead();
    avail = avail < limit ? avail : limit;
    if (T->exact || avail < kSkipMin || T->clocks < retry_at || m->irq_region || m->s_axi_arvalid ||
        m->s_axi_awvalid || m->s_axi_wvalid || m->s_axi_rready || m->s_axi_bready) {
        tick();
        return 1;
    }
    for (size_t i = 0; i < kRootWords; i++) s0[i] = root_word(i);
    tick();
    for (size_t i = 0; i < kRootWords; i++) s1[i] = root_word(i);
    tick();
    moving.clear();
    const uint32_t cyc = (uint32_t)(T->clocks + (uint64_t)T->cycle_offset);
    bool fixed = true;
    for (size_t i = 0; i < kRootWords && fixed; i++) {
        const uint32_t v = root_word(i), d1 = s1[i] - s0[i], d2 = v - s1[i];
        if (d1 == 0 && d2 == 0) continue;
        fixed = d1 == 1 && d2 == 1 && v - cyc + 8u <= 16u;
        moving.push_back(i);
    }
    const uint64_t k = avail - 2 - 2;  // two clocks simulated, two left at the stretch's end
    if (!fixed || m->mon_hazard || m->irq_region) {
        retry_at = T->clocks + kSkipRetry;
        return 2;
    }
    for (size_t i : moving) set_root_word(i, root_word(i) + (uint32_t)k);
    T->clocks += k, T->skipped += k;
    drop_beats(k);
    return 2 + k;
}

// one transaction at a time, as the Cortex-A9's GP port issues the application's accesses
uint32_t axi_read(uint32_t addr) {
    Vbt_twin *m = T->m.get();
    m->s_axi_araddr = addr, m->s_axi_arvalid = 1, m->s_axi_rready = 1;
    bool addr_done = false;
    for (int i = 0; i < 1000; i++) {
        tick();
        if (hs.ar) m->s_axi_arvalid = 0, addr_done = true;
        if (addr_done && hs.r) {
            m->s_axi_rready = 0;
            if (hs.resp) T->bus_errors++;
            return hs.rdata;
        }
    }
    T->bus_errors++;  // no answer in 1000 clocks (the firmware's drivers time out too)
    m->s_axi_arvalid = 0, m->s_axi_rready = 0;
    return 0;
}

void axi_write(uint32_t addr, uint32_t v) {
    Vbt_twin *m = T->m.get();
    m->s_axi_awaddr = addr, m->s_axi_wdata = v, m->s_axi_wstrb = 0xF;
    m->s_axi_awvalid = 1, m->s_axi_wvalid = 1, m->s_axi_bready = 1;
    bool addr_done = false;
    for (int i = 0; i < 1000; i++) {
        tick();
        if (hs.aw) m->s_axi_awvalid = 0, m->s_axi_wvalid = 0, addr_done = true;  // bt_axi_blob takes both at once
        if (addr_done && hs.b) {
            m->s_axi_bready = 0;
            if (hs.resp) T->bus_errors++;
            return;
        }
    }
    T->bus_errors++;
    m->s_axi_awvalid = m->s_axi_wvalid = 0, m->s_axi_bready = 0;
}

uint32_t p_ip_read(void *, uint32_t off) { return axi_read(off); }
void p_ip_write(void *, uint32_t off, uint32_t v) { axi_write(off, v); }
int p_can_send(void *, const bt_can_frame *f) {
    std::printf("C %03X %u ", f->id, f->dlc);
    for (int i = 0; i < f->dlc && i < 8; i++) std::printf("%02X", f->data[i]);
    std::printf("\n");
    return 0;
}
int p_can_recv(void *, bt_can_frame *f) {
    if (T->can_in.empty()) return 0;
    *f = T->can_in.front();
    T->can_in.pop_front();
    return 1;
}
size_t p_uart_read(void *, uint8_t *buf, size_t max) {
    size_t n = 0;
    while (n < max && !T->uart_in.empty()) buf[n++] = T->uart_in.front(), T->uart_in.pop_front();
    return n;
}
size_t p_uart_write(void *, const char *text, size_t len) {
    for (size_t i = 0; i < len; i++) {
        if (text[i] == '\n') {
            std::printf("U %s\n", T->uart_line.c_str());
            T->uart_line.clear();
        } else {
            T->uart_line += text[i];
        }
    }
    return len;
}
uint64_t p_time_ns(void *) { return T->clocks * 10u; }  // the 100 MHz FCLK0

// the camera bus: a transaction takes its bits at 400 kHz (start, address, bytes with their acknowledge,
// a repeated start and address for a read, stop) on the twin's 100 MHz clock; the camera streams on
void run_clocks(uint64_t n);
int p_i2c_xfer(void *ctx, uint8_t addr, const uint8_t *w, size_t wlen, uint8_t *r, size_t rlen) {
    const uint64_t bits = 1 + 9 * (1 + wlen) + (rlen ? 1 + 9 * (1 + rlen) : 0) + 1;
    T->i2c_bits += bits;
    run_clocks(bits * 100000000u / 400000u);
    return bt_sm_xfer(static_cast<bt_sensor_model *>(ctx), addr, w, wlen, r, rlen) == 0 ? BT_I2C_OK : BT_I2C_NACK_ADDR;
}
bt_i2c_bus kCameraBus = {nullptr, p_i2c_xfer};

// the twin's CAN is the host's python-can bus: always on it, never in error, any bit rate
void p_can_status(void *, bt_can_health *h) { *h = bt_can_health{0, 0, 0, 0, 1, 1, 0, 0, 0}; }
int p_can_set_bitrate(void *, uint32_t) { return 0; }

bt_platform kPlatform = {nullptr, p_ip_read, p_ip_write, p_can_send, p_can_recv, p_can_status, p_can_set_bitrate,
                         p_uart_read, p_uart_write, p_time_ns, nullptr, nullptr, 0};

// the interrupt: served between clocks while the line is high (the handler's bus accesses clock the model)
// --serve: the UIO device on a Unix socket
struct Server {
    int listen_fd = -1, reg_fd = -1, evt_fd = -1;
    bool enabled = true;
    uint32_t count = 0;
} S;

bool read_all(int fd, void *buf, size_t n) {
    auto *p = static_cast<uint8_t *>(buf);
    while (n) {
        const ssize_t r = read(fd, p, n);
        if (r <= 0) return false;
        p += r, n -= (size_t)r;
    }
    return true;
}

void drop_client() {
    if (S.reg_fd >= 0) close(S.reg_fd);
    if (S.evt_fd >= 0) close(S.evt_fd);
    S.reg_fd = S.evt_fd = -1;
    S.enabled = true;
}

// one register request (the socket is readable)
void serve_register() {
    uint8_t q[9];
    if (!read_all(S.reg_fd, q, sizeof q)) return drop_client();
    uint32_t off, v, out = 0;
    std::memcpy(&off, q + 1, 4), std::memcpy(&v, q + 5, 4);
    if (q[0] == 'R') out = axi_read(off);
    else if (q[0] == 'W') axi_write(off, v);
    if (write(S.reg_fd, &out, 4) != 4) drop_client();
}

// an event socket message: a 4-byte 1 re-enables
void serve_event() {
    uint32_t v;
    if (!read_all(S.evt_fd, &v, 4)) return drop_client();
    if (v == 1) S.enabled = true;
}

void accept_client() {
    const int c = accept(S.listen_fd, nullptr, nullptr);
    if (c < 0) return;
    if (S.reg_fd < 0) S.reg_fd = c;
    else if (S.evt_fd < 0) S.evt_fd = c, S.enabled = true;
    else close(c);  // one client (two connections) at a time
}

// poll the client's connections (and stdin when stdin_ready is given), serve what is ready;
// returns poll's result
int serve_ready(int timeout_ms, bool *stdin_ready = nullptr) {
    pollfd p[4] = {{S.listen_fd, POLLIN, 0}, {S.reg_fd, POLLIN, 0}, {S.evt_fd, POLLIN, 0},
                   {stdin_ready ? 0 : -1, POLLIN, 0}};
    const int r = poll(p, 4, timeout_ms);
    if (r <= 0) return r;
    if (p[0].revents & POLLIN) accept_client();
    if (S.reg_fd >= 0 && (p[1].revents & (POLLIN | POLLHUP))) serve_register();
    if (S.evt_fd >= 0 && (p[2].revents & (POLLIN | POLLHUP))) serve_event();
    if (stdin_ready) *stdin_ready = p[3].revents & (POLLIN | POLLHUP);
    return r;
}

// after an event: serve the client until it re-enables the interrupt (at most 10 s of wall time)
void wait_for_enable() {
    for (int waited_ms = 0; S.evt_fd >= 0 && !S.enabled;) {
        if (serve_ready(100) == 0 && (waited_ms += 100) >= 10000) {
            std::printf("U twin: the client did not re-enable the interrupt within 10 s\n");
            return;
        }
    }
}

void serve() {
    if (S.listen_fd >= 0) {  // the device of a client: an event, then the clock waits for its handler
        if (S.evt_fd >= 0 && S.enabled && T->m->irq_region) {
            S.enabled = false;
            S.count++;
            if (write(S.evt_fd, &S.count, 4) != 4) return drop_client();
            wait_for_enable();
        }
        return;
    }
    if (T->ready && !T->in_irq && T->m->irq_region) {
        T->in_irq = true;
        bt_app_on_ip_irq(&T->app, 0);
        T->in_irq = false;
    }
}

void run(uint64_t n) {
    for (uint64_t i = 0; i < n;) {
        i += step(n - i);
        serve();
    }
}

// clocks inside the application (an I2C transfer): the camera goes on, no interrupt is taken
void run_clocks(uint64_t n) {
    for (uint64_t i = 0; i < n;) i += step(n - i);
}

// the sensor's next frame: its live window and timing (pixel clocks to 100 MHz clocks)
void sensor_exposure() {
    bt_sm_frame f;
    bt_sm_readout(&T->sensor, &f);
    if (f.pixclk_hz) T->pixclk_hz = f.pixclk_hz;  // 0: a PLL outside its limits (counted as a violation)
    T->latched[0] = f.x0, T->latched[1] = f.y0, T->latched[2] = f.x0 + f.w - 1, T->latched[3] = f.y0 + f.h - 1;
    const double k = 100e6 / T->pixclk_hz;
    T->rate = T->pixclk_hz / 100e6 > 3.0 ? 3.0 : T->pixclk_hz / 100e6;
    T->hblank = (uint32_t)(f.hblank_clocks * k + 0.5);
    T->vblank = (uint32_t)((double)(f.frame_clocks - (uint64_t)f.h * f.row_clocks) * k + 0.5);
    // the exposure this frame integrated: its shutter rows of its row time (MTV-7/MTP-5)
    T->exposure_ns = (uint64_t)((double)f.shutter_rows * f.row_clocks * 1e9 / T->pixclk_hz + 0.5);
}

void push_beat(const Beat &b, uint64_t n = 1) {
    if (!n) return;
    T->cam_beats += n;
    if (!T->cam.empty()) {
        Beat &l = T->cam.back().b;
        if (l.fv == b.fv && l.lv == b.lv && l.dv == b.dv && l.data == b.data && l.keep == b.keep && !l.latch &&
            !b.latch) {
            T->cam.back().n += n;
            return;
        }
    }
    T->cam.push_back({b, n});
}

bool queue_frame(const char *path, std::string &err) {
    FILE *f = std::fopen(path, "rb");
    if (!f) return err = "cannot read " + std::string(path), false;
    int w = 0, h = 0, maxval = 0;
    const bool ok = std::fscanf(f, "P5 %d %d %d", &w, &h, &maxval) == 3 && w > 0 && h > 0 && maxval <= 255;
    std::vector<uint8_t> px;
    if (ok) {
        std::fgetc(f);
        px.resize((size_t)w * h);
        if (std::fread(px.data(), 1, px.size(), f) != px.size()) px.clear();
    }
    std::fclose(f);
    if (px.empty()) return err = "not an 8-bit PGM: " + std::string(path), false;
    const uint32_t *l = T->latched;
    if ((uint32_t)w != l[2] - l[0] + 1 || (uint32_t)h != l[3] - l[1] + 1)
        return err = "frame of " + std::to_string(w) + "x" + std::to_string(h) + " for a window of " +
                     std::to_string(l[2] - l[0] + 1) + "x" + std::to_string(l[3] - l[1] + 1),
               false;
    const Beat idle_line{1, 0, 0, 0, 7}, idle_frame{0, 0, 0, 0, 7};
    push_beat(idle_line);
    double credit = 0;  // pixels the camera has delivered but not yet sent (the pixel rate)
    for (int y = 0; y < h; y++) {
        for (int b = 0; b < (w + 2) / 3; b++) {
            while ((credit += T->rate) < 3.0) push_beat({1, 1, 0, 0, 7});
            credit -= 3.0;
            uint32_t data = 0, keep = 0;
            for (int i = 0; i < 3; i++)
                if (3 * b + i < w) data |= (uint32_t)px[(size_t)y * w + 3 * b + i] << (8 * i), keep |= 1u << i;
            push_beat({1, 1, 1, data, keep});
        }
        push_beat(idle_line, T->hblank);
    }
    uint32_t blank = T->vblank;
    if (T->has_sensor) { // FRAME_VALID falls: the sensor latches its registers
        Beat end = idle_frame;
        end.latch = 1;
        push_beat(end);
        T->latches++;
        blank = blank ? blank - 1 : 0;
    }
    push_beat(idle_frame, blank);
    return true;
}

}  // namespace

int main(int argc, char **argv) {
    T = new Twin();
    if (argc >= 2 && !std::strcmp(argv[argc - 1], "--exact")) T->exact = true, argc--;
    if (argc >= 3 && !std::strcmp(argv[argc - 2], "--sensor")) {
        const bool v034 = !std::strcmp(argv[argc - 1], "mt9v034"), p031 = !std::strcmp(argv[argc - 1], "mt9p031");
        if (!v034 && !p031) {
            std::printf("U twin: unknown sensor %s (mt9v034, mt9p031)\n", argv[argc - 1]);
            return 1;
        }
        bt_sm_init(&T->sensor, v034 ? BT_SM_MT9V034 : BT_SM_MT9P031, v034 ? 0x48 : 0x5D);
        T->has_sensor = true;
        // the master clocks: the MT9V034's SYSCLK is its pixel clock (26.66 MHz, MTV-8); the MT9P031 gets a
        // 24 MHz EXTCLK and its driver sets the PLL up to 96 MHz (MTP-10): the model's PLL gives the rate
        T->sensor.extclk_hz = v034 ? 26660000u : 24000000u;
        T->pixclk_hz = v034 ? 26660000u : 96000000u;
        kCameraBus.ctx = &T->sensor;
        kPlatform.camera_i2c = &kCameraBus;
        kPlatform.camera_extclk_hz = T->sensor.extclk_hz;
        argc -= 2;
    }
    if (argc == 3 && !std::strcmp(argv[1], "--serve")) {
        sockaddr_un a{};
        a.sun_family = AF_UNIX;
        std::snprintf(a.sun_path, sizeof a.sun_path, "%s", argv[2]);
        unlink(argv[2]);
        S.listen_fd = socket(AF_UNIX, SOCK_STREAM, 0);
        if (S.listen_fd < 0 || bind(S.listen_fd, (sockaddr *)&a, sizeof a) != 0 || listen(S.listen_fd, 2) != 0) {
            std::printf("U twin: cannot serve on %s\n", argv[2]);
            return 1;
        }
    }
    Vbt_twin *m = T->m.get();
    m->s_axi_aresetn = 0;
    m->cam_lost = 0;
    for (int i = 0; i < 10; i++) tick();
    m->s_axi_aresetn = 1;
    for (int i = 0; i < 10; i++) tick();
    // where the IP's cycle counter stands against the twin's clock (what step() may advance)
    T->cycle_offset = (int64_t)axi_read(BT_REGS_CYCLE_COUNTER_ADDR) - (int64_t)T->clocks;
    bt_app_status st = BT_APP_OK;
    if (S.listen_fd < 0) {
        st = bt_app_init(&T->app, &kPlatform, 0, 0);
        T->ready = st == BT_APP_OK;
    } else {  // no application: the sensor is the IP's size
        const uint32_t size = axi_read(BT_REGS_SIZE_ADDR);
        T->app.ip_width = (size & BT_REGS_SIZE_MAX_WIDTH_MASK) >> BT_REGS_SIZE_MAX_WIDTH_SHIFT;
        T->app.ip_height = (size & BT_REGS_SIZE_MAX_HEIGHT_MASK) >> BT_REGS_SIZE_MAX_HEIGHT_SHIFT;
    }
    T->sensor_w = T->app.ip_width, T->sensor_h = T->app.ip_height;
    T->latched[2] = T->sensor_w - 1, T->latched[3] = T->sensor_h - 1;
    if (T->has_sensor) { // the frame the firmware configured the sensor in is not streamed: its end latches
        bt_sm_frame_end(&T->sensor);
        sensor_exposure();
    }
    if (!T->ready && S.listen_fd < 0) std::printf("U twin: the application did not find the IP (%d)\n", (int)st);
    std::printf("D %" PRIu64 "\n", T->clocks);
    std::fflush(stdout);
    char line[4096];
    for (;;) {
        if (S.listen_fd >= 0) {  // between commands: serve the client until a command comes
            for (bool line_ready = false; !line_ready;)
                if (serve_ready(-1, &line_ready) < 0) break;
        }
        if (!std::fgets(line, sizeof line, stdin)) break;
        line[strcspn(line, "\n")] = 0;
        char path[3000];
        unsigned long long n = 0;
        unsigned id = 0, sw = 0, sh = 0, hb = 0, vb = 0;
        double rate = 0;
        char hex[40] = {0};
        if (T->has_sensor && !std::strncmp(line, "camera ", 7)) {
            std::printf("U twin: the camera is the sensor model (--sensor): its registers set the timing\n");
        } else if (std::sscanf(line, "camera %u %u %u %u %lf", &sw, &sh, &hb, &vb, &rate) == 5) {
            if (sw < 1 || sh < 1 || sw > T->app.ip_width || sh > T->app.ip_height || rate <= 0 || rate > 3) {
                std::printf("U twin: camera %ux%u at %g pixels a clock does not fit the IP\n", sw, sh, rate);
            } else {
                T->sensor_w = sw, T->sensor_h = sh, T->hblank = hb, T->vblank = vb, T->rate = rate;
                T->latched[0] = T->latched[1] = 0, T->latched[2] = sw - 1, T->latched[3] = sh - 1;
            }
        } else if (!std::strcmp(line, "expose")) {
            if (T->has_sensor) sensor_exposure(); // what the sensor latched at the last frame's end
            // the readout starts behind what is still queued (a sensor's vertical blanking)
            std::printf("W %u %u %u %u %" PRIu64 " %" PRIu64 "\n", T->latched[0], T->latched[1], T->latched[2],
                        T->latched[3], T->clocks + T->cam_beats, T->exposure_ns);
        } else if (std::sscanf(line, "frame %2999s", path) == 1) {
            std::string err;
            if (!queue_frame(path, err)) std::printf("U twin: %s\n", err.c_str());
            // a sensor streams on: the frame's readout ends (its registers latch), its vertical blanking
            // stays queued and the next frame follows it, whatever the firmware does meanwhile
            while (T->has_sensor ? T->latches > 0 : !T->cam.empty()) {
                step(T->cam_beats);
                serve();
            }
        } else if (std::sscanf(line, "run %llu", &n) == 1) {
            run(n);
        } else if (!T->ready && (!std::strncmp(line, "uart ", 5) || !std::strncmp(line, "can ", 4))) {
            std::printf("U twin: no application in --serve mode\n");
        } else if (!std::strncmp(line, "uart ", 5)) {
            for (const char *p = line + 5; *p; p++) T->uart_in.push_back((uint8_t)*p);
            T->uart_in.push_back('\n');
            while (bt_app_poll(&T->app)) {
            }
        } else if (std::sscanf(line, "can %x %39s", &id, hex) >= 1) {
            bt_can_frame f{};
            f.id = id;
            const size_t len = std::strlen(hex) / 2;
            f.dlc = (uint8_t)(len > 8 ? 8 : len);
            for (int i = 0; i < f.dlc; i++) {
                unsigned b = 0;
                std::sscanf(hex + 2 * i, "%2x", &b);
                f.data[i] = (uint8_t)b;
            }
            T->can_in.push_back(f);
            while (bt_app_poll(&T->app)) {
            }
        } else if (!std::strcmp(line, "quit")) {
            break;
        } else {
            std::printf("U twin: unknown command %s\n", line);
        }
        if (T->ready)
            while (bt_app_poll(&T->app)) {
            }
        std::printf("D %" PRIu64 " %d %" PRIu64 "\n", T->clocks, T->bus_errors, T->skipped);
        std::fflush(stdout);
    }
    m->final();
    return 0;
}
