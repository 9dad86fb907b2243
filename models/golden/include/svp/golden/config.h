#pragma once
// Parameters of the golden stereo pipeline (SPEC sections 2-6), with the
// SPEC defaults and range checks. No SystemC here.
#include <string>
#include "svp/golden/params.h"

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

    // --- Board-faithful options (README "The board profile"; docs/fidelity.md).
    // Each reproduces one measured property of the authors' board; the defaults
    // are the SPEC. Any non-default value selects the plain board implementation
    // (board_sgm.h) instead of the SPEC kernel.

    // Image edges. Spec: SPEC 2/3/5 (census only for census-valid pixels, CMAX
    // cost for x - d < r, disparity 0 outside). Stream: the HLS loop streams
    // column c = 0..W-1 and works on the window centred at x = c - r; window
    // pixels outside the image (or outside the block's input rows) are 0; the
    // right census codes of the d-window hold 0 for centres never streamed in
    // this row (x - d < -r); the cost is the popcount for every d; column c of
    // the output holds the disparity of centre c - r, columns 0 and W-1 are 0;
    // the aggregation's left and right image edges are at columns 0 and W-1.
    // Key sgm.edges = spec | stream.
    enum class Edges { Spec, Stream };
    Edges edges = Edges::Spec;
    // Where the >> 2 of SPEC 4 applies. Smooth (SPEC): L = min(C + (S >> 2), 255).
    // Total: L = min((C + S) >> 2, 255), what the C expression `cost + sum >> 2`
    // computes (+ binds tighter than >>). Key sgm.shift_scope = smooth | total.
    enum class ShiftScope { Smooth, Total };
    ShiftScope shift_scope = ShiftScope::Smooth;
    // Disparities searched: [d_first, D - 1 - d_skip_top]. The others are not
    // computed: their L entries stay 255 (like the SPEC 4 pads), so the d-1 / d+1
    // terms next to the searched range never win. Keys sgm.d_first, sgm.d_skip_top.
    int d_first = 0;
    int d_skip_top = 0;
    // Section geometry. Spec: SPEC 6. Driver: the authors' driver, with
    // SECTION = (H - 2*(filter_size/2)) / N rows: block k reads input rows
    // [k*SECTION, k*SECTION + SECTION + filter_size - 1) (clamped to the image),
    // aggregates from the first of them (centre row k*SECTION - r, window rows
    // above its input read as 0) and writes every centre row it computes; where
    // blocks overlap, the lower-numbered block writes last and wins. Keys
    // sgm.sections = spec | driver, sgm.filter_size (the driver's FILTER_SIZE, odd 3..15).
    enum class Sections { Spec, Driver };
    Sections sections = Sections::Spec;
    int filter_size = 9;
    // Rows y >= H - 2r are never written (0), as on the board. Key sgm.drop_last_rows.
    bool drop_last_rows = false;
    // The output argmin looks only at the searched disparities whose right-image
    // centre is inside the image, d <= x (x = the pixel's centre column: c - r
    // with sgm.edges = stream, c otherwise; none: d_first is output); L is still
    // computed and stored for every searched d, and M(p), the minimum the
    // neighbours' T use, stays the minimum over all of them. Fits every D = 92
    // dump of the board (docs/fidelity.md section 7). Key sgm.argmin_visible.
    bool argmin_visible = false;
    // The d+1 term of T_q at the last searched disparity d_last = D-1-d_skip_top.
    // Spec: the entry above the searched range holds Lmax and never wins (SPEC 4's
    // pad). Wrap: the board's: that entry still holds Lmax = 2^B - 1 (B =
    // sgm.cost_bits; cost_row is set to its maximum at the frame start and only
    // the searched slots are written), and the term adds P1 to it in the stored
    // width B: (Lmax + P1) mod 2^B = P1 - 1; T_q(d_last) = (min(...) - M(q)) mod 2^B
    // as well. So a neighbour with M(q) <= P1 - 1 pulls d_last down to
    // T_q = P1 - 1 - M(q) (the board's isolated salt at the top of the range), and
    // one with M(q) >= P1 makes T_q(d_last) about 2^B (d_last is never chosen
    // there). Only the top end: the same rule at d_first loses on every dump.
    // docs/fidelity.md 7.11. Key sgm.top_pad = spec | wrap.
    enum class TopPad { Spec, Wrap };
    TopPad top_pad = TopPad::Spec;
    // The first r + 1 searched disparities, d_first .. d_first + r (r = window/2),
    // take the matching cost of d - 1: the right window one column to the right
    // of SPEC 3's (centre x - d + 1), as if the first r + 1 iterations of the
    // board's d loop read the right codes one step behind. The other d as in
    // SPEC 3 / sgm.edges. Needs d_first >= 1 (d_first - 1 is a real disparity).
    // On every one of the 17 dumps tried, +0.10 .. +1.2 points, the optimum at
    // exactly r + 1 costs for the 5x5, 7x7 and 9x9 builds (docs/fidelity.md 7.12).
    // Key sgm.near_lag.
    bool near_lag = false;
    // Width B of the path-sum accumulator S(d) (SPEC 4's sum of the T_q over
    // the causal neighbours): 0 = exact (SPEC), else S(d) is kept modulo 2^B,
    // an adder that wraps. On the board (B = 8) a normal S stays below 256
    // when 4 * P2 < 256 and the wrap acts only where sgm.top_pad = wrap has
    // made a neighbour's T_q(d_last) about 2^8: S(d_last) then wraps to a small
    // value, and d_last wins (a share of the top salt). On all 14 D = 92 dumps
    // tried, +0.33 .. +1.55 points each at its refitted P2 <= 63 (0 on the two
    // P1 = 1 builds, where every such T wraps and their sum stays large); the
    // D = 80 build loses 0.41 at every P2 (its S is wider). docs/fidelity.md 7.13.
    // Key sgm.sum_bits, 0 or 4..16.
    int sum_bits = 0;
    // A statistical stand-in for the board's salt (docs/fidelity.md 7.5, 7.8):
    // no rule found reproduces where the board's outputs jump to the ends of
    // the searched range, so Stat draws them per pixel from a seeded hash at
    // the rate the D = 92 dumps show against the margins M(p) - (C(d_last) >> 2)
    // (top) and M(p) - (C(d_first) >> 2) (bottom) (board_salt_rate). It acts on
    // the output only (the stored L and M(p) are unchanged, as on the board) and
    // is for quality estimates that include the salt, never a model of where
    // it is: the positions are random. Keys sgm.salt = off | stat, sgm.salt_seed.
    enum class Salt { Off, Stat };
    Salt salt = Salt::Off;
    int salt_seed = 1;

    // --- Arithmetic knobs that trade quality for resources (README "Arithmetic
    // knobs"). The defaults are the SPEC; both the SPEC kernel and the board
    // implementation honour them.

    // Width B of the stored cost vector (cost_row, the single storage, and
    // min_row): every place SPEC 4 clamps L or pads with 255 uses
    // Lmax = 2^B - 1 instead: L(p,d) = min(C(p,d) + (S(d) >> 2), Lmax), a
    // neighbour outside the section acts as all Lmax (T = 0), unsearched and
    // pad disparities hold Lmax. T_q, S and the +P1/+P2 terms are computed
    // wide as in SPEC 4 (their result is <= L(q,d) <= Lmax anyway), C is not
    // clamped on its own (only through L). Key sgm.cost_bits, 5..8.
    int cost_bits = 8;
    int cost_max() const { return (1 << cost_bits) - 1; }

    // The causal paths aggregated: a set of SPEC 4's neighbours q of p = (x, y),
    // bit i for the i-th of them in SPEC order: l = (x-1, y), tl = (x-1, y-1),
    // t = (x, y-1), tr = (x+1, y-1). S(d) sums T_q(d) over the selected q only;
    // the >> 2 of SPEC 4 stays (no renormalisation). Key sgm.paths: the names
    // joined by '+' (any order, each once, at least one), printed in SPEC order.
    enum Path : unsigned { PathL = 1, PathTL = 2, PathT = 4, PathTR = 8 };
    static constexpr unsigned kAllPaths = PathL | PathTL | PathT | PathTR;
    unsigned paths = kAllPaths;
    // Any of tl, t, tr: the row above is read (cost_row and min_row exist).
    bool uses_row_above() const { return (paths & (PathTL | PathT | PathTR)) != 0; }
    int path_count() const { return __builtin_popcount(paths & kAllPaths); }

    // True when any board-faithful option above differs from the SPEC.
    bool board_path() const {
        return edges != Edges::Spec || shift_scope != ShiftScope::Smooth || d_first != 0 || d_skip_top != 0 ||
               sections != Sections::Spec || drop_last_rows || argmin_visible || top_pad != TopPad::Spec || near_lag ||
               sum_bits != 0 || salt != Salt::Off;
    }
    int d_last() const { return disparities - 1 - d_skip_top; }

    int radius() const { return window / 2; }
    int cmax() const { return window * window - 1; }

    // Throws svp::Error with a one-line message naming the first bad value.
    void validate() const;
    // Sets one `sgm.*` key from text; false when the key is not an sgm key.
    // Throws svp::Error for a malformed value.
    bool set(const std::string& key, const std::string& value);
    // The keys of the fields above (image.*, sgm.*): name, range, meaning;
    // each default is the field's initializer (config.cpp).
    static const ParamTable<SgmConfig>& params();
};

// sgm.paths: "l+t" (any order) -> the bit set; throws svp::Error naming the
// problem (empty, an unknown name, a name twice). paths_text is the canonical
// spelling: the names in SPEC order (l, tl, t, tr) joined by '+'.
unsigned parse_paths(const std::string& text);
std::string paths_text(unsigned paths);

// Parses a whole decimal integer or throws svp::Error naming `what`.
int parse_int(const std::string& text, const std::string& what);
double parse_double(const std::string& text, const std::string& what);

}  // namespace svp
