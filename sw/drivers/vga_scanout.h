#pragma once
// Driver for the VGA scanout IP (register map in models/vga/vga_scanout.h).
#include <cstdint>
#include "camera_hw.h"
#include "vga_scanout_hw.h"

namespace vga {
using namespace vga_hw;
void enable(uintptr_t base, bool colour, uint32_t gain);
void show(uintptr_t base, uint32_t framebuffer);  // takes effect at the next frame start
}  // namespace vga

// Driver for the camera capture path (register map in models/camera/camera.h).
namespace camera {
using namespace camera_hw;
void start(uintptr_t base, const uint32_t* left, const uint32_t* right, int slots);
// Polls until a frame newer than `after` is complete; returns its sequence
// number and slot, which it holds (the camera does not overwrite it) until
// release(). (Polling, so the camera's interrupt cannot wake the WFI that
// waits for the accelerators.)
uint32_t wait_frame(uintptr_t base, uint32_t after, int* slot);
void release(uintptr_t base, int slot);
}  // namespace camera
