#pragma once
// median_filter AXI-Lite map, in the shape of Vivado HLS's generated xmedian_filter_hw.h.
// Included by the driver (xmedian_filter.h) and the model (models/median).
#include "xhls_ctrl_hw.h"

constexpr uint32_t XMEDIAN_FILTER_CONTROL_ADDR_AP_CTRL = xhls_hw::ADDR_AP_CTRL;
constexpr uint32_t XMEDIAN_FILTER_CONTROL_ADDR_GIE = xhls_hw::ADDR_GIE;
constexpr uint32_t XMEDIAN_FILTER_CONTROL_ADDR_IER = xhls_hw::ADDR_IER;
constexpr uint32_t XMEDIAN_FILTER_CONTROL_ADDR_ISR = xhls_hw::ADDR_ISR;
constexpr uint32_t XMEDIAN_FILTER_CONTROL_ADDR_PIN_DATA = 0x10;
constexpr uint32_t XMEDIAN_FILTER_CONTROL_ADDR_POUT_DATA = 0x18;
