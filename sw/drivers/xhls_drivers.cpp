// The per-IP entry points of the generated drivers, over xhls_ctrl.
#include "bsp/bsp.h"
#include "xhls_ctrl.h"
#include "xmedian_filter.h"
#include "xremap_hls.h"
#include "xsgm_greycost.h"

#define XHLS_DRIVER(T, P)                                                                         \
    int P##_Initialize(T* i, uintptr_t base) {                                                    \
        i->Control_BaseAddress = base;                                                            \
        i->IsReady = 0x11111111u;                                                                 \
        return 0;                                                                                 \
    }                                                                                             \
    void P##_Start(T* i) { xhls::start(i->Control_BaseAddress); }                                 \
    uint32_t P##_IsDone(T* i) { return xhls::is_done(i->Control_BaseAddress); }                   \
    uint32_t P##_IsIdle(T* i) { return xhls::is_idle(i->Control_BaseAddress); }                   \
    void P##_InterruptGlobalEnable(T* i) { xhls::interrupt_global_enable(i->Control_BaseAddress, true); } \
    void P##_InterruptEnable(T* i, uint32_t m) { xhls::interrupt_enable(i->Control_BaseAddress, m); }    \
    void P##_InterruptClear(T* i, uint32_t m) { xhls::interrupt_clear(i->Control_BaseAddress, m); }      \
    uint32_t P##_InterruptGetStatus(T* i) { return xhls::interrupt_status(i->Control_BaseAddress); }

XHLS_DRIVER(XRemap_hls, XRemap_hls)
XHLS_DRIVER(XSgm_greycost, XSgm_greycost)
XHLS_DRIVER(XMedian_filter, XMedian_filter)

void XRemap_hls_Set_map_data(XRemap_hls* i, uint32_t a) { Xil_Out32(i->Control_BaseAddress + XREMAP_HLS_CONTROL_ADDR_MAP_DATA_DATA, a); }
void XRemap_hls_Set_pin(XRemap_hls* i, uint32_t a) { Xil_Out32(i->Control_BaseAddress + XREMAP_HLS_CONTROL_ADDR_PIN_DATA, a); }
void XRemap_hls_Set_pout(XRemap_hls* i, uint32_t a) { Xil_Out32(i->Control_BaseAddress + XREMAP_HLS_CONTROL_ADDR_POUT_DATA, a); }
void XSgm_greycost_Set_inL(XSgm_greycost* i, uint32_t a) { Xil_Out32(i->Control_BaseAddress + XSGM_GREYCOST_CONTROL_ADDR_INL_DATA, a); }
void XSgm_greycost_Set_inR(XSgm_greycost* i, uint32_t a) { Xil_Out32(i->Control_BaseAddress + XSGM_GREYCOST_CONTROL_ADDR_INR_DATA, a); }
void XSgm_greycost_Set_outD(XSgm_greycost* i, uint32_t a) { Xil_Out32(i->Control_BaseAddress + XSGM_GREYCOST_CONTROL_ADDR_OUTD_DATA, a); }
void XMedian_filter_Set_pin(XMedian_filter* i, uint32_t a) { Xil_Out32(i->Control_BaseAddress + XMEDIAN_FILTER_CONTROL_ADDR_PIN_DATA, a); }
void XMedian_filter_Set_pout(XMedian_filter* i, uint32_t a) { Xil_Out32(i->Control_BaseAddress + XMEDIAN_FILTER_CONTROL_ADDR_POUT_DATA, a); }
