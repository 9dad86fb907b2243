#pragma once
// Capture device (USB camera + v4l2 path, modelled as one PS peripheral at
// USB0's address) register map: driver and model share it.
#include <cstdint>

namespace camera_hw {
constexpr uint32_t CTRL = 0x00;        // bit0 streaming
constexpr uint32_t SEQ = 0x04;         // frames completed (RO)
constexpr uint32_t SLOT = 0x08;        // slot of the last one (RO)
constexpr uint32_t IRQ_STATUS = 0x0C;  // bit0 frame complete (W1C)
constexpr uint32_t IRQ_ENABLE = 0x10;  // bit0
constexpr uint32_t NSLOTS = 0x14;      // slots in use (<= MAX_SLOTS)
constexpr uint32_t HOLD = 0x18;        // bit i: the CPU holds slot i (never written, like a dequeued v4l2 buffer)
constexpr uint32_t DROPPED = 0x1C;     // frames dropped because every slot was held (RO)
constexpr uint32_t SLOT_LEFT = 0x20, SLOT_RIGHT = 0x24;  // + 8 * slot: frame buffer addresses
constexpr int MAX_SLOTS = 16;
constexpr uint32_t SPAN = 0x1000;
}  // namespace camera_hw
