// SPDX-License-Identifier: MIT
// bt_twin: the host platform of the digital twin. The firmware's application (ps_baremetal/app,
// the same C sources as the ARM build) runs on the Verilator model of the synthesized bt_axi_blob
// (AXI4-Lite wrapper, result FIFOs, interrupt lines, core): every register access of the
// application is an AXI4-Lite transaction on the netlist, clocked together with the camera stream,
// and the application's interrupt handler runs whenever irq_region is high between clocks.
// Driven over stdin/stdout by blobtrack.twin, one command a line:
//   frame PATH HBLANK VBLANK   stream a PGM frame (3 pixels a clock) and run until it is done
//   run N                      N clocks (interrupts served)
//   uart TEXT                  a console line into the application's UART
//   can ID HEXDATA             a CAN frame into the application
//   quit
// Output lines: "C id dlc data" (CAN frames the application sends), "U text" (its console
// output), "D clocks" (the command is done).
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "Vbt_twin.h"
#include "verilated.h"

extern "C" {
#include "bt_app.h"
}

double sc_time_stamp() { return 0; }

namespace {

struct Beat {
    uint8_t fv, lv, dv;
    uint32_t data, keep;
};

struct Twin {
    std::unique_ptr<VerilatedContext> ctx{new VerilatedContext};
    std::unique_ptr<Vbt_twin> m{new Vbt_twin(ctx.get())};
    uint64_t clocks = 0;
    std::deque<Beat> cam;  // the camera's next beats, one a clock
    std::deque<uint8_t> uart_in;
    std::deque<bt_can_frame> can_in;
    std::string uart_line;
    bt_app app;
    bool in_irq = false, ready = false;
    int bus_errors = 0;
};

Twin *T;

void tick() {
    Vbt_twin *m = T->m.get();
    if (!T->cam.empty()) {
        const Beat b = T->cam.front();
        T->cam.pop_front();
        m->cam_fv = b.fv, m->cam_lv = b.lv, m->cam_dv = b.dv, m->cam_data = b.data, m->cam_keep = b.keep;
    } else {
        m->cam_fv = m->cam_lv = m->cam_dv = 0, m->cam_keep = 7;
    }
    m->s_axi_aclk = 0;
    m->eval();
    m->s_axi_aclk = 1;
    m->eval();
    T->clocks++;
}

uint32_t axi_read(uint32_t addr) {
    Vbt_twin *m = T->m.get();
    m->s_axi_araddr = addr, m->s_axi_arvalid = 1, m->s_axi_rready = 1;
    for (int i = 0; i < 1000; i++) {
        const bool accepted = m->s_axi_arready;
        tick();
        if (accepted) m->s_axi_arvalid = 0;
        if (m->s_axi_rvalid) {
            const uint32_t v = m->s_axi_rdata;
            if (m->s_axi_rresp) T->bus_errors++;
            tick();
            m->s_axi_rready = 0;
            return v;
        }
    }
    T->bus_errors++;
    m->s_axi_arvalid = 0;
    return 0;
}

void axi_write(uint32_t addr, uint32_t v) {
    Vbt_twin *m = T->m.get();
    m->s_axi_awaddr = addr, m->s_axi_wdata = v, m->s_axi_wstrb = 0xF;
    m->s_axi_awvalid = 1, m->s_axi_wvalid = 1, m->s_axi_bready = 1;
    for (int i = 0; i < 1000; i++) {
        const bool accepted = m->s_axi_awready;
        tick();
        if (accepted) m->s_axi_awvalid = 0, m->s_axi_wvalid = 0;
        if (m->s_axi_bvalid) {
            if (m->s_axi_bresp) T->bus_errors++;
            tick();
            m->s_axi_bready = 0;
            return;
        }
    }
    T->bus_errors++;
    m->s_axi_awvalid = m->s_axi_wvalid = 0;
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

const bt_platform kPlatform = {nullptr, p_ip_read, p_ip_write, p_can_send, p_can_recv, nullptr, nullptr,
                               p_uart_read, p_uart_write, p_time_ns};

// the interrupt: served between clocks while the line is high (the handler's bus accesses clock the model)
void serve() {
    if (T->ready && !T->in_irq && T->m->irq_region) {
        T->in_irq = true;
        bt_app_on_ip_irq(&T->app, 0);
        T->in_irq = false;
    }
}

void run(uint64_t n) {
    for (uint64_t i = 0; i < n; i++) {
        tick();
        serve();
    }
}

bool queue_frame(const char *path, int hblank, int vblank) {
    FILE *f = std::fopen(path, "rb");
    if (!f) return false;
    int w = 0, h = 0, maxval = 0;
    const bool ok = std::fscanf(f, "P5 %d %d %d", &w, &h, &maxval) == 3 && w > 0 && h > 0 && maxval <= 255;
    std::vector<uint8_t> px;
    if (ok) {
        std::fgetc(f);
        px.resize((size_t)w * h);
        if (std::fread(px.data(), 1, px.size(), f) != px.size()) px.clear();
    }
    std::fclose(f);
    if (px.empty()) return false;
    T->cam.push_back({1, 0, 0, 0, 7});
    for (int y = 0; y < h; y++) {
        for (int b = 0; b < (w + 2) / 3; b++) {
            uint32_t data = 0, keep = 0;
            for (int i = 0; i < 3; i++)
                if (3 * b + i < w) data |= (uint32_t)px[(size_t)y * w + 3 * b + i] << (8 * i), keep |= 1u << i;
            T->cam.push_back({1, 1, 1, data, keep});
        }
        for (int i = 0; i < hblank; i++) T->cam.push_back({1, 0, 0, 0, 7});
    }
    for (int i = 0; i < vblank; i++) T->cam.push_back({0, 0, 0, 0, 7});
    return true;
}

}  // namespace

int main() {
    T = new Twin();
    Vbt_twin *m = T->m.get();
    m->s_axi_aresetn = 0;
    m->cam_lost = 0;
    for (int i = 0; i < 10; i++) tick();
    m->s_axi_aresetn = 1;
    for (int i = 0; i < 10; i++) tick();
    const bt_app_status st = bt_app_init(&T->app, &kPlatform, 0, 0);
    T->ready = st == BT_APP_OK;
    if (!T->ready) std::printf("U twin: the application did not find the IP (%d)\n", (int)st);
    std::printf("D %" PRIu64 "\n", T->clocks);
    std::fflush(stdout);
    char line[4096];
    while (std::fgets(line, sizeof line, stdin)) {
        line[strcspn(line, "\n")] = 0;
        char path[3000];
        int hb = 0, vb = 0;
        unsigned long long n = 0;
        unsigned id = 0;
        char hex[40] = {0};
        if (std::sscanf(line, "frame %2999s %d %d", path, &hb, &vb) == 3) {
            if (!queue_frame(path, hb, vb)) std::printf("U twin: cannot read %s\n", path);
            while (!T->cam.empty()) {
                tick();
                serve();
            }
            run(2000);  // the frame's last regions and its record
        } else if (std::sscanf(line, "run %llu", &n) == 1) {
            run(n);
        } else if (!std::strncmp(line, "uart ", 5)) {
            for (const char *p = line + 5; *p; p++) T->uart_in.push_back((uint8_t)*p);
            T->uart_in.push_back('\n');
            bt_app_poll(&T->app);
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
            bt_app_poll(&T->app);
        } else if (!std::strcmp(line, "quit")) {
            break;
        } else {
            std::printf("U twin: unknown command %s\n", line);
        }
        bt_app_poll(&T->app);
        std::printf("D %" PRIu64 " %d\n", T->clocks, T->bus_errors);
        std::fflush(stdout);
    }
    m->final();
    return 0;
}
