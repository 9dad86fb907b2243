#pragma once
// Parameters of the golden stereo pipeline (SPEC sections 2-6), with the
// SPEC defaults and range checks. No SystemC here.
#include <string>

namespace svp {

struct SgmConfig {
    int width = 640;
    int height = 480;
    int disparities = 92;  // D, 1..256
    int window = 7;        // census window w: odd, 3..9
    int p1 = 8;            // 0 <= P1 <= P2 <= 255
    int p2 = 96;
    int blocks = 5;        // N sections, one per SGM block

    int radius() const { return window / 2; }
    int cmax() const { return window * window - 1; }

    // Throws svp::Error with a one-line message naming the first bad value.
    void validate() const;
    // Sets one `sgm.*` key from text; false when the key is not an sgm key.
    // Throws svp::Error for a malformed value.
    bool set(const std::string& key, const std::string& value);
};

// Parses a whole decimal integer or throws svp::Error naming `what`.
int parse_int(const std::string& text, const std::string& what);
double parse_double(const std::string& text, const std::string& what);

}  // namespace svp
