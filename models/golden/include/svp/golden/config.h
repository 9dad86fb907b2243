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

    // --- Hardware-matching options (see README "Agreement with the FPGA").
    // The defaults are the SPEC behaviour; the others reproduce what the
    // authors' board dumps (reference/fpga/outputs) show.

    // Census comparison. Lt (SPEC 2): bit = I(q) < I(p). Le: bit = I(q) <= I(p)
    // (equivalently, for the costs, I(q) > I(p): complementing every code
    // leaves all Hamming distances unchanged). Key sgm.census_compare = lt | le.
    enum class CensusCompare { Lt, Le };
    CensusCompare census_compare = CensusCompare::Lt;
    // Output column alignment: the disparity of centre column x is written at
    // column x + out_col_shift (columns with no source are 0). The board's
    // output is r = window/2 columns late (its census window trails the pixel
    // stream), i.e. out_col_shift = r. Key sgm.out_col_shift, -64..64.
    int out_col_shift = 0;
    // Rows each block aggregates above its section before its first output row
    // (warm-up, results discarded; SPEC 6: 0 = fresh start at the section).
    // The board dumps show no seams at the section boundaries. Key
    // sgm.section_overlap, 0..height.
    int section_overlap = 0;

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
