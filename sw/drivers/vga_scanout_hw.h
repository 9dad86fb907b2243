#pragma once
// VGA scanout (project-defined IP) register map: driver and model share it.
#include <cstdint>

namespace vga_hw {
constexpr uint32_t CTRL = 0x00;       // bit0 enable, bit1 colour map (0 grey, 1 jet)
constexpr uint32_t FB_BASE = 0x04;    // framebuffer address, latched at each frame start
constexpr uint32_t STATUS = 0x08;     // bit0 in vertical blank; [31:16] frames shown (mod 65536) (RO)
constexpr uint32_t UNDERFLOW = 0x0C;  // lines whose fetch finished after their first pixel (RO)
constexpr uint32_t GAIN = 0x10;       // grey = min(255, disparity * GAIN / 16); reset 32
constexpr uint32_t CTRL_ENABLE = 1u << 0, CTRL_JET = 1u << 1;
constexpr uint32_t SPAN = 0x10000;
}  // namespace vga_hw
