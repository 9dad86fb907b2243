#pragma once
// Driver for remap_hls in the shape of Vivado HLS's generated xremap_hls.h.
#include <cstdint>
#include "xremap_hls_hw.h"

struct XRemap_hls {
    uintptr_t Control_BaseAddress = 0;
    uint32_t IsReady = 0;
};

int XRemap_hls_Initialize(XRemap_hls* inst, uintptr_t base);
void XRemap_hls_Start(XRemap_hls* inst);
uint32_t XRemap_hls_IsDone(XRemap_hls* inst);
uint32_t XRemap_hls_IsIdle(XRemap_hls* inst);
void XRemap_hls_Set_map_data(XRemap_hls* inst, uint32_t addr);
void XRemap_hls_Set_pin(XRemap_hls* inst, uint32_t addr);
void XRemap_hls_Set_pout(XRemap_hls* inst, uint32_t addr);
void XRemap_hls_InterruptGlobalEnable(XRemap_hls* inst);
void XRemap_hls_InterruptEnable(XRemap_hls* inst, uint32_t mask);
void XRemap_hls_InterruptClear(XRemap_hls* inst, uint32_t mask);
uint32_t XRemap_hls_InterruptGetStatus(XRemap_hls* inst);
