#pragma once
// Limits on what the tool reads (issue 11): every input file is size-checked
// and, for the text formats whose parsers recurse (yaml-cpp, OpenCV
// FileStorage), nesting-checked before the parser sees it, so no input can
// exhaust the stack, the memory or the clock. Each limit is far above what a
// real input needs and is named in the message that refuses it.
#include <cstddef>
#include <string>

namespace svp {

namespace limits {
constexpr size_t kPlatformFileBytes = 1u << 20;     // platform / scenario / timing YAML: 1 MiB (ours are < 4 kB)
constexpr size_t kHwhFileBytes = 64u << 20;         // Vivado .hwh: 64 MiB (the board's is 380 kB)
constexpr size_t kFileStorageBytes = 512u << 20;    // OpenCV maps/calibrations: a 4096x4096 map as YAML text is ~400 MB
constexpr size_t kImageFileBytes = 512u << 20;      // one image file
constexpr int kNestingDepth = 64;                   // YAML/JSON/XML nesting (ours: 3)
constexpr int kImageSide = 8192;                    // pixels per side of an input image (platform: 4096)
constexpr size_t kYamlKeys = 4096;                  // flattened keys of one platform file (ours: ~60)
}  // namespace limits

// The whole file, after checking that it is a regular file of at most
// max_bytes; throws svp::Error "<path>: ..." otherwise.
std::string read_text_file(const std::string& path, size_t max_bytes, const std::string& what = "file");

// Refuses text nested deeper than max_depth: flow brackets [ { (outside
// quotes and comments) plus the block structure of YAML (indentation and the
// "- " / "? " / ": " indicators that open a nested block at the start of a
// line). A conservative upper bound of what a YAML or FileStorage parser
// would recurse on; throws svp::Error naming the path and the line.
void check_nesting(const std::string& text, const std::string& path, int max_depth = limits::kNestingDepth);

}  // namespace svp
