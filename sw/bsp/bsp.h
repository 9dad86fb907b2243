#pragma once
// Board support the firmware is written against (the Xilinx standalone BSP
// names where there is one). On the board these are volatile pointer
// accesses, usleep, the global timer and WFI; in stereo-vp the CPU model
// implements them. Nothing here says which.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

uint32_t Xil_In32(uintptr_t addr);
void Xil_Out32(uintptr_t addr, uint32_t value);
// Bulk copies between the CPU and physical memory (memcpy through a mapping
// of the contiguous buffer, as PYNQ's xlnk/`/dev/mem` gives it).
void Xil_MemWrite(uintptr_t dst, const void* src, size_t len);
void Xil_MemRead(void* dst, uintptr_t src, size_t len);
void Xil_DCacheFlushRange(uintptr_t addr, size_t len);
int bsp_usleep(unsigned long us);
// Global timer in microseconds since reset.
uint64_t bsp_time_us();
// Enables one GIC interrupt ID / waits (WFI) until an enabled one is pending.
void bsp_irq_enable(int id);
void bsp_wait_for_interrupt();
// Reads a file from the boot medium (SD card); false when it is missing.
bool bsp_read_file(const std::string& name, std::vector<uint8_t>& data);
