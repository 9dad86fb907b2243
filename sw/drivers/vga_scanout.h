#pragma once
// Driver for the VGA scanout IP (register map in models/vga/vga_scanout.h).
#include <cstdint>

namespace vga {
constexpr uint32_t CTRL = 0x00, FB_BASE = 0x04, STATUS = 0x08, UNDERFLOW = 0x0C, GAIN = 0x10;
void enable(uintptr_t base, bool colour, uint32_t gain);
void show(uintptr_t base, uint32_t framebuffer);  // takes effect at the next frame start
}  // namespace vga

// Driver for the camera capture path (register map in models/camera/camera.h).
namespace camera {
constexpr uint32_t CTRL = 0x00, SEQ = 0x04, SLOT = 0x08, IRQ_STATUS = 0x0C, IRQ_ENABLE = 0x10, NSLOTS = 0x14,
                   HOLD = 0x18;
constexpr uint32_t SLOT_LEFT = 0x20, SLOT_RIGHT = 0x24;  // + 8 * slot
void start(uintptr_t base, const uint32_t* left, const uint32_t* right, int slots);
// Polls until a frame newer than `after` is complete; returns its sequence
// number and slot, which it holds (the camera does not overwrite it) until
// release(). (Polling, so the camera's interrupt cannot wake the WFI that
// waits for the accelerators.)
uint32_t wait_frame(uintptr_t base, uint32_t after, int* slot);
void release(uintptr_t base, int slot);
}  // namespace camera
