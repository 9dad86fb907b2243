#pragma once
// Driver for SGM_GreyCost in the shape of Vivado HLS's generated xsgm_greycost.h.
#include <cstdint>
#include "xsgm_greycost_hw.h"

struct XSgm_greycost {
    uintptr_t Control_BaseAddress = 0;
    uint32_t IsReady = 0;
};

int XSgm_greycost_Initialize(XSgm_greycost* inst, uintptr_t base);
void XSgm_greycost_Start(XSgm_greycost* inst);
uint32_t XSgm_greycost_IsDone(XSgm_greycost* inst);
uint32_t XSgm_greycost_IsIdle(XSgm_greycost* inst);
void XSgm_greycost_Set_inL(XSgm_greycost* inst, uint32_t addr);
void XSgm_greycost_Set_inR(XSgm_greycost* inst, uint32_t addr);
void XSgm_greycost_Set_outD(XSgm_greycost* inst, uint32_t addr);
void XSgm_greycost_InterruptGlobalEnable(XSgm_greycost* inst);
void XSgm_greycost_InterruptEnable(XSgm_greycost* inst, uint32_t mask);
void XSgm_greycost_InterruptClear(XSgm_greycost* inst, uint32_t mask);
uint32_t XSgm_greycost_InterruptGetStatus(XSgm_greycost* inst);
