#include "bsp/bsp.h"
#include "vga_scanout.h"

namespace vga {
void enable(uintptr_t b, bool colour, uint32_t gain) {
    Xil_Out32(b + GAIN, gain);
    Xil_Out32(b + CTRL, 1u | (colour ? 2u : 0u));
}
void show(uintptr_t b, uint32_t fb) { Xil_Out32(b + FB_BASE, fb); }
}  // namespace vga

namespace camera {
void start(uintptr_t b, const uint32_t* left, const uint32_t* right, int slots) {
    for (int i = 0; i < slots; ++i) {
        Xil_Out32(b + SLOT_LEFT + 8 * i, left[i]);
        Xil_Out32(b + SLOT_RIGHT + 8 * i, right[i]);
    }
    Xil_Out32(b + NSLOTS, uint32_t(slots));
    Xil_Out32(b + IRQ_ENABLE, 1);
    Xil_Out32(b + CTRL, 1);
}

uint32_t wait_frame(uintptr_t b, uint32_t after, int* slot) {
    for (;;) {
        const uint32_t seq = Xil_In32(b + SEQ);
        if (seq > after) {
            *slot = int(Xil_In32(b + SLOT));
            Xil_Out32(b + HOLD, Xil_In32(b + HOLD) | (1u << *slot));  // dequeue: ours until release()
            Xil_Out32(b + IRQ_STATUS, 1);  // write 1 to clear
            return seq;
        }
        bsp_usleep(200);  // like a blocking VIDIOC_DQBUF
    }
}
void release(uintptr_t b, int slot) { Xil_Out32(b + HOLD, Xil_In32(b + HOLD) & ~(1u << slot)); }
}  // namespace camera
