#pragma once
// Driver for median_filter in the shape of Vivado HLS's generated xmedian_filter.h.
#include <cstdint>
#include "xmedian_filter_hw.h"

struct XMedian_filter {
    uintptr_t Control_BaseAddress = 0;
    uint32_t IsReady = 0;
};

int XMedian_filter_Initialize(XMedian_filter* inst, uintptr_t base);
void XMedian_filter_Start(XMedian_filter* inst);
uint32_t XMedian_filter_IsDone(XMedian_filter* inst);
uint32_t XMedian_filter_IsIdle(XMedian_filter* inst);
void XMedian_filter_Set_pin(XMedian_filter* inst, uint32_t addr);
void XMedian_filter_Set_pout(XMedian_filter* inst, uint32_t addr);
void XMedian_filter_InterruptGlobalEnable(XMedian_filter* inst);
void XMedian_filter_InterruptEnable(XMedian_filter* inst, uint32_t mask);
void XMedian_filter_InterruptClear(XMedian_filter* inst, uint32_t mask);
uint32_t XMedian_filter_InterruptGetStatus(XMedian_filter* inst);
