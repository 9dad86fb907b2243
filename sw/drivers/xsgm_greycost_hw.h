#pragma once
// SGM_GreyCost AXI-Lite map, in the shape of Vivado HLS's generated xsgm_greycost_hw.h.
// Included by the driver (xsgm_greycost.h) and the model (models/sgm).
#include "xhls_ctrl_hw.h"

constexpr uint32_t XSGM_GREYCOST_CONTROL_ADDR_AP_CTRL = xhls_hw::ADDR_AP_CTRL;
constexpr uint32_t XSGM_GREYCOST_CONTROL_ADDR_GIE = xhls_hw::ADDR_GIE;
constexpr uint32_t XSGM_GREYCOST_CONTROL_ADDR_IER = xhls_hw::ADDR_IER;
constexpr uint32_t XSGM_GREYCOST_CONTROL_ADDR_ISR = xhls_hw::ADDR_ISR;
constexpr uint32_t XSGM_GREYCOST_CONTROL_ADDR_INL_DATA = 0x10;
constexpr uint32_t XSGM_GREYCOST_CONTROL_ADDR_INR_DATA = 0x18;
constexpr uint32_t XSGM_GREYCOST_CONTROL_ADDR_OUTD_DATA = 0x20;
