#pragma once
// The stereo application that runs on the ARM: the published driver's flow
// (SPEC 8). Addresses come from the hardware description (xparameters.h on
// the board); options from the command line / platform file.
#include <cstdint>
#include <string>
#include <vector>

struct XParameters {
    std::vector<uintptr_t> remap_base;  // remap_hls_0, remap_hls_1 (left, right)
    std::vector<uintptr_t> sgm_base;    // SGM_GreyCost_0..N-1
    std::vector<int> remap_irq, sgm_irq;
    uintptr_t vga_base = 0, camera_base = 0;
    int camera_irq = 0;
    int width = 640, height = 480;
    int pipelines = 1;  // whole pipelines: remap_base/sgm_base hold pipeline 0's instances, then pipeline 1's, ...
    // a disparity median filter after the SGM blocks (one pipeline), or none: the
    // firmware filters each disparity frame into `filtered` and shows that
    std::vector<uintptr_t> median_base;
};

struct AppConfig {
    int frames = 3;              // disparity frames to produce
    bool double_buffer = true;   // remap frame n+1 while the SGM blocks work on frame n
    // (single buffering only) start the SGM blocks together with the remaps on
    // the buffer being rectified, without waiting for them: a buffer race, for
    // studying read-after-write hazards (firmware.buffering = shared)
    bool shared_buffer = false;
    bool use_irq = true;         // wait for ap_done by interrupt (else poll CTRL)
    unsigned poll_us = 50;       // polling period
    bool rectify = true;         // false: the camera delivers rectified frames (RealSense)
    uint32_t buffer_base = 0x10000000;  // the one contiguous buffer
    int camera_slots = 3;
    bool vga_colour = false;
    uint32_t vga_gain = 32;
    std::string left_map_file = "left_map.bin", right_map_file = "right_map.bin";
    // Rows between the SGM blocks' inL/inR/outD: 0 = SPEC 6 (block k at row
    // floor(k*H/N)); else the authors' driver's SECTION_HEIGHT (block k at row
    // k*SECTION_HEIGHT, ADDRESS_OFFSET = SECTION_HEIGHT*W bytes), e.g. 94.
    int sgm_section_rows = 0;
};

// Runs the application; returns 0, or a negative code after printing why.
int stereo_app(const XParameters& hw, const AppConfig& cfg);

// Where stereo_app places its buffers (also used by tests and the report):
// the camera slots, the two maps, then per pipeline two rectified pairs and
// two disparity frames (ping-pong).
struct BufferLayout {
    struct Pipeline {
        uint32_t rect_left[2], rect_right[2], disparity[2];
        uint32_t filtered[2] = {0, 0};  // the median filter's output (only with hw.median_base)
    };
    std::vector<uint32_t> raw_left, raw_right;
    uint32_t map_left = 0, map_right = 0;
    std::vector<Pipeline> pipe;
    uint32_t end = 0;
};
// Camera slots the application asks for: its setting, or more with several
// pipelines (each holds a slot while it rectifies; the camera needs a spare).
int camera_slots_for(const XParameters& hw, const AppConfig& cfg);
BufferLayout buffer_layout(const XParameters& hw, const AppConfig& cfg);
