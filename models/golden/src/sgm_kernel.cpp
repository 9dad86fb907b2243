// The golden model's SIMD kernel (SPEC 2-5), written once with Highway and
// compiled for every target below; hwy's dynamic dispatch (HWY_EXPORT /
// HWY_DYNAMIC_DISPATCH: a table indexed by the CPU's best target, chosen on
// the first call) picks one at run time. No GCC target_clones/ifunc: the
// loader's ifunc resolvers crash under ThreadSanitizer (issue 11).
//
// Layout and arithmetic (the argument for each step is next to its code):
//  * census codes in byte planes (sgm_kernel.h): the Hamming distance of a
//    pixel to D right pixels is, per plane, one XOR + one 8-bit popcount per
//    vector of disparities (VPOPCNTB of AVX512_BITALG on AVX3_DL, a nibble
//    table elsewhere; VPOPCNTDQ counts 32/64-bit lanes, which would need the
//    costs repacked into bytes, so the byte form is the one that fits);
//  * one vector of D 8-bit lanes per pixel, in chunks of the vector width N,
//    lanes d >= D padded with 255;
//  * the single storage keeps, per pixel of the row above, not L but its
//    transition vector T_q (SPEC 4): T_q depends on q alone, and each q is
//    the left neighbour of one pixel and the top-right, top and top-left
//    neighbour of three, so T is computed once per pixel, right after its L;
//  * S >> 2 of four 8-bit T's without widening (proof at QuarterSum);
//  * disparities are indexed as int (chunk * N + lane), never in 8-bit lanes,
//    so D = 256 (d = 0..255, 258 entries with the two 255 pads) needs nothing special.
//
// Targets: x86 SCALAR (GCC 12.2 has EMU128 disabled by Highway, HWY_BROKEN_EMU128,
// so SCALAR is the portable fallback), SSSE3, SSE4, AVX2, AVX3 (AVX-512
// F/BW/DQ/VL), AVX3_DL (plus BITALG, VPOPCNTDQ, VBMI...); ARM: NEON. SVE/SVE2
// and RVV are left out: their vectors are sizeless types, which C++ cannot
// hold in the fixed arrays of chunk vectors this kernel keeps in registers.

#ifndef SVP_KERNEL_CONFIG_ONCE
#define SVP_KERNEL_CONFIG_ONCE
// Every target the compiler can build, not only those better than the
// -march baseline: SCALAR and SSSE3 too, so the tests can force each one.
#define HWY_COMPILE_ALL_ATTAINABLE
// Highway 1.0.3 builds AVX3_DL (Ice Lake level: VPOPCNTB/VPOPCNTDQ) only on request.
#define HWY_WANT_AVX3_DL
#define HWY_DISABLED_TARGETS (HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | HWY_RVV)
#endif

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>

#include "svp/golden/sgm_kernel.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/sgm_kernel.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace svp {
namespace kernel {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D8 = hn::ScalableTag<uint8_t>;
using V8 = hn::Vec<D8>;
constexpr size_t kN = hn::MaxLanes(D8());  // lanes per vector: 1 (SCALAR), 16, 32, 64
static_assert(kN <= size_t(kMaxLanes) && kMaxLanes % kN == 0, "buffers are padded for 64-lane vectors");

int64_t TargetOf() { return HWY_TARGET; }

// ---------------------------------------------------------------- census

// SPEC 2 on the rows of `out` (reset by the caller): bit k of pixel x is
// I(x + dx_k, y + dy_k) < I(x, y), positions in raster order without the
// centre. A mirrored image is census'd as its reversed rows with the
// offsets mirrored (dx -> -dx): index i = W-1-x of the reversed row holds
// I(x), and i - dx holds I(x + dx), so every bit keeps its SPEC meaning.
void CensusRows(const uint8_t* image, size_t stride, CensusPlanes* out_planes) {
    CensusPlanes& out = *out_planes;
    const D8 d;
    const int w = out.width, h = out.height, r = out.window / 2, nbits = out.window * out.window - 1;
    const int nb = out.planes;
    const int span = 2 * r + 1;
    // Ring of the 2r+1 input rows in use, each with 64 pad bytes before and
    // 128 after the pixels, so full vectors at x + dx never leave it.
    constexpr int kPre = 64;
    const size_t rpitch = size_t(w) + kPre + 128;
    std::vector<uint8_t> ring(rpitch * size_t(span), 0);
    int offset[80];  // of bit k: row slot delta (dy) folded in below, column dx'
    int dyk[80];
    {
        int k = 0;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                if (dy == 0 && dx == 0) continue;
                dyk[k] = dy;
                offset[k] = out.mirrored ? -dx : dx;
                ++k;
            }
    }
    auto load_row = [&](int yy) {
        uint8_t* dst = &ring[size_t(yy % span) * rpitch + kPre];
        const uint8_t* src = image + size_t(yy) * stride;
        if (out.mirrored)
            for (int i = 0; i < w; ++i) dst[i] = src[w - 1 - i];
        else
            std::memcpy(dst, src, size_t(w));
    };
    int loaded_end = -1;  // rows [.., loaded_end) are in the ring
    const V8 zero = hn::Zero(d);
    for (int y = out.row0; y < out.row0 + out.rows; ++y) {
        if (y < r || y >= h - r || w <= 2 * r) {  // no census code on this row
            for (int j = 0; j < nb; ++j) std::memset(out.plane(y, j), 0, out.pitch);
            continue;
        }
        if (loaded_end < y - r) loaded_end = y - r;
        for (; loaded_end <= y + r; ++loaded_end) load_row(loaded_end);
        const uint8_t* rows[80];
        for (int k = 0; k < nbits; ++k) rows[k] = &ring[size_t((y + dyk[k]) % span) * rpitch + kPre] + offset[k];
        const uint8_t* centre = &ring[size_t(y % span) * rpitch + kPre];
        for (int j = 0; j < nb; ++j) {
            uint8_t* dst = out.plane(y, j);
            const int kend = std::min(nbits, 8 * j + 8);
            for (int x = 0; x < w; x += int(kN)) {
                const V8 c = hn::LoadU(d, centre + x);
                V8 acc = zero;
                for (int k = 8 * j; k < kend; ++k) {
                    const V8 q = hn::LoadU(d, rows[k] + x);
                    acc = hn::Or(acc, hn::IfThenElseZero(hn::Lt(q, c), hn::Set(d, uint8_t(1u << (k - 8 * j)))));
                }
                hn::StoreU(acc, d, dst + x);
            }
            // not census-valid: x < r or x >= W - r (the same indices mirrored); pad 0
            std::memset(dst, 0, size_t(r));
            std::memset(dst + (w - r), 0, out.pitch - size_t(w - r));
        }
    }
}

// ----------------------------------------------------------- aggregation

// Lane i of the result: cur[i-1], and prev's last lane at i = 0. This is
// L(d-1) for the chunk `cur`, with `prev` the chunk below (or all 255: the
// d = -1 term "left out" of SPEC 4 never wins a min against L(d) <= 255).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V ShiftUp1(D d, V cur, V prev) {
    constexpr size_t N = hn::MaxLanes(D());
    if constexpr (N == 1) {
        (void)d;
        (void)cur;
        return prev;
    }
#if HWY_TARGET != HWY_SCALAR  // (SCALAR has no block ops; N == 1 there)
    else if constexpr (N == 16) {
        return hn::CombineShiftRightBytes<15>(d, cur, prev);
    } else if constexpr (N == 32) {
        // t: each 128-bit block of t = the block below it in (prev, cur)
        const V t = hn::ConcatLowerUpper(d, cur, prev);
        return hn::CombineShiftRightBytes<15>(d, cur, t);
    } else {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
        const V t{_mm512_alignr_epi32(cur.raw, prev.raw, 12)};  // blocks: prev3 cur0 cur1 cur2
        return hn::CombineShiftRightBytes<15>(d, cur, t);
#else
        static_assert(N <= 32, "no 1-lane shift for this vector width");
        return cur;
#endif
    }
#endif
}

// Lane i: cur[i+1], and next's first lane at the last lane (L(d+1)).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V ShiftDown1(D d, V cur, V next) {
    constexpr size_t N = hn::MaxLanes(D());
    if constexpr (N == 1) {
        (void)d;
        (void)cur;
        return next;
    }
#if HWY_TARGET != HWY_SCALAR  // (SCALAR has no block ops; N == 1 there)
    else if constexpr (N == 16) {
        return hn::CombineShiftRightBytes<1>(d, next, cur);
    } else if constexpr (N == 32) {
        const V t = hn::ConcatLowerUpper(d, next, cur);  // blocks: cur1 next0
        return hn::CombineShiftRightBytes<1>(d, t, cur);
    } else {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
        const V t{_mm512_alignr_epi32(next.raw, cur.raw, 4)};  // blocks: cur1 cur2 cur3 next0
        return hn::CombineShiftRightBytes<1>(d, t, cur);
#else
        static_assert(N <= 32, "no 1-lane shift for this vector width");
        return cur;
#endif
    }
#endif
}

#if HWY_TARGET != HWY_SCALAR
// Halves folded with Min down to one 128-bit block.
template <class D>
HWY_INLINE hn::Vec<hn::Full128<uint8_t>> MinTo128(D d, hn::Vec<D> v) {
    if constexpr (hn::MaxLanes(D()) > 16) {
        const hn::Half<D> dh;
        return MinTo128(dh, hn::Min(hn::LowerHalf(dh, v), hn::UpperHalf(dh, v)));
    } else {
        (void)d;
        return v;
    }
}
#endif

// min over the lanes of v, in every lane: the halves folded down to 128
// bits (cheap narrow ops), byte pairs into 16-bit lanes, PHMINPOSUW (SSE4
// and later; a shuffle tree on SSSE3/NEON), and the byte broadcast back.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V MinOfLanesU8(D d, V v) {
    constexpr size_t N = hn::MaxLanes(D());
    if constexpr (N == 1) {
        (void)d;
        return v;
    }
#if HWY_TARGET != HWY_SCALAR
    else {
        const hn::Full128<uint8_t> d8;
        const hn::Full128<uint16_t> d16;
        const auto m8 = MinTo128(d, v);
        const auto pairs = hn::Min(m8, hn::BitCast(d8, hn::ShiftRight<8>(hn::BitCast(d16, m8))));
        // every 16-bit lane = the min (<= 255): bytes m, 0, m, 0, ...
        const auto m16 = hn::MinOfLanes(d16, hn::And(hn::BitCast(d16, pairs), hn::Set(d16, uint16_t{0xFF})));
        const auto m = hn::BitCast(d8, m16);
        if constexpr (N == 16) {
            return hn::TableLookupBytes(m, hn::Zero(d8));
        } else {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
            if constexpr (N == 64) return V{_mm512_broadcastb_epi8(m.raw)};
#endif
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
            if constexpr (N == 32) return V{_mm256_broadcastb_epi8(m.raw)};
#endif
            return hn::Set(d, hn::GetLane(m));
        }
    }
#endif
}

// floor((a + b + c + e) / 4) of four 8-bit values, exactly, in 8-bit lanes
// (S(d) >> 2 of SPEC 4: each T <= P2 <= 255, S up to 1020, which 8 bits do
// not hold). AverageRound is ceil((x + y) / 2) (PAVGB), exact in 8 bits.
// Proof. Let s = a+b, t = c+e, P = avg(a,b) = (s + e1)/2 with e1 = s mod 2 =
// (a^b) & 1, Q = avg(c,e) = (t + e2)/2 likewise, n = P + Q. Then
// S = s + t = 2n - (e1 + e2), so floor(S/4) = floor((2n - e1 - e2)/4):
//   e1 + e2 = 0: floor(n/2) = ceil(n/2) - (n mod 2) = avg(P,Q) - ((P^Q) & 1);
//   e1 + e2 = 2: floor((n-1)/2) = ceil(n/2) - 1;
//   e1 + e2 = 1: floor((2n-1)/4); n = 2k gives k-1, n = 2k+1 gives k, which
//                is ceil(n/2) - 1 in both cases.
// So floor(S/4) = avg(P,Q) - ((e1 | e2 | (P^Q)) & 1) = avg(P,Q) - (((a^b) |
// (c^e) | (P^Q)) & 1). Every intermediate is an average of bytes (<= 255)
// and the result is >= 0, so nothing wraps. The tests check it against
// (a+b+c+e) >> 2 exhaustively over the residues mod 4 and on random values,
// per target (SgmReference.QuarterSumExact).
template <class V>
HWY_INLINE V QuarterSum(V a, V b, V c, V e, V one) {
    const V p = hn::AverageRound(a, b), q = hn::AverageRound(c, e);
    const V odd = hn::And(hn::Or(hn::Or(hn::Xor(a, b), hn::Xor(c, e)), hn::Xor(p, q)), one);
    return hn::Sub(hn::AverageRound(p, q), odd);
}

void QuarterSumLanes(const uint8_t* a, const uint8_t* b, const uint8_t* c, const uint8_t* e, size_t n,
                     uint8_t* out) {
    const D8 d;
    const V8 one = hn::Set(d, 1);
    size_t i = 0;
    for (; i + kN <= n; i += kN)
        hn::StoreU(QuarterSum(hn::LoadU(d, a + i), hn::LoadU(d, b + i), hn::LoadU(d, c + i), hn::LoadU(d, e + i), one),
                   d, out + i);
    for (; i < n; ++i) out[i] = uint8_t((a[i] + b[i] + c[i] + e[i]) >> 2);  // tail (the tests use none)
}

// One section's rows with vectors of tag DT. NC = the number of chunks of kN disparities when it is
// known at compile time (the chunk vectors then live in registers), 0 for
// the general case (nc from the arguments, vectors in stack arrays).
// kSpec: the SPEC arithmetic (sgm.cost_bits = 8, all four paths), compiled
// without the two knobs' extra operations; otherwise (README "Arithmetic
// knobs") L is clamped at Lmax = 2^cost_bits - 1 and the T of an unselected
// path is masked to 0 before the sum.
template <class DT, int NC, bool kSpec>
void AggregateRowsT(const CensusPlanes& left, const CensusPlanes& right, const AggregationParams& p, int nc_run,
                    int row_begin, int row_end, uint8_t* out, uint8_t* tbuf) {
    using V8 = hn::Vec<DT>;
    const DT d;
    constexpr size_t kN = hn::MaxLanes(DT());
    constexpr int kArr = NC > 0 ? NC : int(256 / kN);  // D <= 256
    const int nc = NC > 0 ? NC : nc_run;
    const int w = left.width, h = left.height, r = left.window / 2, nb = left.planes;
    const int dn = p.disparities;
    const size_t stride = size_t(nc) * kN;  // bytes per pixel's T vector
    // T of the row above (told) and of this row (tnew), pixel x at
    // (x + 1) * stride: the entries x = -1 and x = W stay 0, the T of a
    // neighbour outside the image (SPEC 4: as if all 255, so T = 0); the
    // whole of told is 0 at the section's first row.
    uint8_t* told = tbuf;
    uint8_t* tnew = tbuf + size_t(w + 2) * stride;
    std::memset(tbuf, 0, 2 * size_t(w + 2) * stride);

    const V8 zero = hn::Zero(d), k255 = hn::Set(d, 255), one = hn::Set(d, 1);
    const V8 vp1 = hn::Set(d, uint8_t(p.p1)), vp2 = hn::Set(d, uint8_t(p.p2));
    const V8 vcmax = hn::Set(d, uint8_t(left.window * left.window - 1));
    // sgm.cost_bits: Lmax; sgm.paths: all-ones (selected) or zero masks of the
    // left, top-left, top and top-right T (SPEC 4's order, bits 0..3).
    const V8 vlmax = hn::Set(d, uint8_t((1u << p.cost_bits) - 1));
    const V8 mask_l = (p.paths & 1) ? k255 : zero, mask_tl = (p.paths & 2) ? k255 : zero;
    const V8 mask_t = (p.paths & 4) ? k255 : zero, mask_tr = (p.paths & 8) ? k255 : zero;
    // Lanes d >= D get cost 255, so L = 255 there: never below the min of
    // the real lanes, never the first argmin, and as the d+1 term of lane
    // D-1 it never wins (255 + P1 saturates to 255 >= L(D-1)).
    V8 pad[kArr], flat[kArr];
    for (int c = 0; c < nc; ++c) {
        const int real = std::clamp(dn - c * int(kN), 0, int(kN));
        pad[c] = hn::IfThenZeroElse(hn::FirstN(d, size_t(real)), k255);
        flat[c] = hn::Or(vcmax, pad[c]);  // C of a pixel with no census code (SPEC 3: CMAX)
    }

    for (int y = row_begin; y < row_end; ++y) {
        const bool row_valid = y >= r && y < h - r;
        const uint8_t* lp = left.plane(y, 0);
        const uint8_t* rp = right.plane(y, 0);
        const size_t pitch = left.pitch;
        uint8_t* drow = out + size_t(y - row_begin) * w;
        V8 tl[kArr];  // T of the left neighbour: 0 at x = 0
        for (int c = 0; c < nc; ++c) tl[c] = zero;
        for (int x = 0; x < w; ++x) {
            const bool valid = row_valid && x >= r && x < w - r;
            // SPEC 3: C(d) = popcount(cL(x) ^ cR(x - d)); cR(x - d) of the
            // mirrored right planes is at index W-1-x+d.
            V8 cost[kArr];
            if (valid) {
                for (int c = 0; c < nc; ++c) cost[c] = zero;
                const size_t i0 = size_t(w - 1 - x);
                for (int j = 0; j < nb; ++j) {
                    const V8 cl = hn::Set(d, lp[size_t(j) * pitch + size_t(x)]);
                    const uint8_t* rj = rp + size_t(j) * pitch + i0;
                    for (int c = 0; c < nc; ++c)
                        cost[c] = hn::Add(cost[c], hn::PopulationCount(hn::Xor(hn::LoadU(d, rj + c * kN), cl)));
                }
                // x - d < r: CMAX (d >= x - r + 1)
                const int ok = x - r + 1;
                if (ok < nc * int(kN))
                    for (int c = 0; c < nc; ++c) {
                        const int n = ok - c * int(kN);
                        if (n < int(kN)) cost[c] = hn::IfThenElse(hn::FirstN(d, size_t(std::max(n, 0))), cost[c], vcmax);
                    }
                cost[nc - 1] = hn::Or(cost[nc - 1], pad[nc - 1]);  // only the last chunk has pad lanes
            } else {
                for (int c = 0; c < nc; ++c) cost[c] = flat[c];
            }

            // SPEC 4: L = min(C + (S >> 2), 255), S = T_left + T_top-left + T_top + T_top-right.
            // C + (S >> 2) <= 80 + 255: SaturatedAdd is that min exactly.
            // Knobs: S sums the selected paths' T only (the others masked to 0,
            // the >> 2 unchanged), and L = min(min(C + (S >> 2), 255), Lmax) =
            // min(C + (S >> 2), Lmax) since Lmax <= 255. Lanes d >= D then hold
            // Lmax: still never below a real lane, nor the first argmin.
            const uint8_t* ta = told + size_t(x + 1) * stride;
            V8 lv[kArr];
            V8 m = k255;
            for (int c = 0; c < nc; ++c) {
                V8 tq;
                if constexpr (kSpec) {
                    tq = QuarterSum(tl[c], hn::Load(d, ta - stride + c * kN), hn::Load(d, ta + c * kN),
                                    hn::Load(d, ta + stride + c * kN), one);
                    lv[c] = hn::SaturatedAdd(cost[c], tq);
                } else {
                    tq = QuarterSum(hn::And(tl[c], mask_l), hn::And(hn::Load(d, ta - stride + c * kN), mask_tl),
                                    hn::And(hn::Load(d, ta + c * kN), mask_t),
                                    hn::And(hn::Load(d, ta + stride + c * kN), mask_tr), one);
                    lv[c] = hn::Min(hn::SaturatedAdd(cost[c], tq), vlmax);
                }
                m = hn::Min(m, lv[c]);
            }
            const V8 mv = MinOfLanesU8(d, m);  // M(p) in every lane

            // SPEC 5: the smallest d with L(d) = M (pad lanes come after every real one).
            // (FindFirstTrue branches; a branch-free select from the mask bits
            // measured slower: 7.0 against 6.1-6.5 ms per frame.)
            intptr_t disp = 0;
            for (int c = nc - 1; c >= 0; --c) {
                const intptr_t i = hn::FindFirstTrue(d, hn::Eq(lv[c], mv));
                disp = i >= 0 ? intptr_t(c) * intptr_t(kN) + i : disp;
            }
            drow[x] = valid ? uint8_t(disp) : 0;

            // T_p(d) = min(L(d), L(d-1) + P1, L(d+1) + P1, M + P2) - M (SPEC 4), for
            // the pixel right of p and the three below it. Saturating adds are
            // exact here: a sum clipped to 255 is still >= L(d) <= 255, so it
            // loses the min to L(d) as the true sum would. T is in [0, P2].
            // (With Lmax < 255 the same holds: L(d) <= Lmax <= 255, so T is
            // SPEC 4's T of the stored, saturated vector, in [0, min(P2, Lmax)].)
            const V8 mp2 = hn::SaturatedAdd(mv, vp2);
            uint8_t* tn = tnew + size_t(x + 1) * stride;
            for (int c = 0; c < nc; ++c) {
                const V8 below = c > 0 ? lv[c - 1] : k255;
                const V8 above = c + 1 < nc ? lv[c + 1] : k255;
                const V8 side = hn::SaturatedAdd(hn::Min(ShiftUp1(d, lv[c], below), ShiftDown1(d, lv[c], above)), vp1);
                const V8 t = hn::Sub(hn::Min(hn::Min(lv[c], side), mp2), mv);
                hn::Store(t, d, tn + c * kN);
                tl[c] = t;
            }
        }
        std::swap(told, tnew);
    }
}

template <class DT, bool kSpec>
void AggregateRowsChunks(const CensusPlanes* left, const CensusPlanes* right, const AggregationParams* p,
                         int row_begin, int row_end, uint8_t* out, uint8_t* tbuf) {
    constexpr size_t N = hn::MaxLanes(DT());
    const int nc = int((size_t(p->disparities) + N - 1) / N);
    switch (nc) {
        case 1: return AggregateRowsT<DT, 1, kSpec>(*left, *right, *p, nc, row_begin, row_end, out, tbuf);
        case 2: return AggregateRowsT<DT, 2, kSpec>(*left, *right, *p, nc, row_begin, row_end, out, tbuf);
        case 3: return AggregateRowsT<DT, 3, kSpec>(*left, *right, *p, nc, row_begin, row_end, out, tbuf);
        case 4: return AggregateRowsT<DT, 4, kSpec>(*left, *right, *p, nc, row_begin, row_end, out, tbuf);
        default: return AggregateRowsT<DT, 0, kSpec>(*left, *right, *p, nc, row_begin, row_end, out, tbuf);
    }
}

// The SPEC arithmetic in its own instantiations (its speed unchanged), the
// knobs (sgm.cost_bits < 8, fewer paths) in others.
template <class DT>
void AggregateRowsWidth(const CensusPlanes* left, const CensusPlanes* right, const AggregationParams* p,
                        int row_begin, int row_end, uint8_t* out, uint8_t* tbuf) {
    if (p->spec()) return AggregateRowsChunks<DT, true>(left, right, p, row_begin, row_end, out, tbuf);
    AggregateRowsChunks<DT, false>(left, right, p, row_begin, row_end, out, tbuf);
}

void AggregateRows(const CensusPlanes* left, const CensusPlanes* right, const AggregationParams* p, int row_begin,
                   int row_end, uint8_t* out, uint8_t* tbuf) {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
    // AVX-512 instructions on 256-bit vectors when that saves a third or more
    // of the lanes and stays within 4 chunks: D in 1..32 and 65..96 (D = 92:
    // 3 x 32 = 96 lanes instead of 2 x 64 = 128). Measured on this CPU
    // (BM_GoldenAggregation, min of 10): D = 92 4.9 ms against 5.4 ms; D = 64
    // equal; D = 128 5.2 ms with 512 bits against 6.3 ms.
    const int rem = p->disparities % 64;
    if (p->disparities <= 128 && rem >= 1 && rem <= 32)
        return AggregateRowsWidth<hn::CappedTag<uint8_t, 32>>(left, right, p, row_begin, row_end, out, tbuf);
#endif
    AggregateRowsWidth<D8>(left, right, p, row_begin, row_end, out, tbuf);
}

}  // namespace HWY_NAMESPACE
}  // namespace kernel
}  // namespace svp
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace svp {
namespace kernel {

HWY_EXPORT(TargetOf);
HWY_EXPORT(CensusRows);
HWY_EXPORT(AggregateRows);
HWY_EXPORT(QuarterSumLanes);

void AlignedBytes::Free::operator()(uint8_t* p) const { std::free(p); }

void AlignedBytes::resize(size_t n) {
    if (n <= size) return;
    const size_t bytes = (n + 63) & ~size_t(63);
    auto* p = static_cast<uint8_t*>(std::aligned_alloc(64, bytes));
    if (!p) throw std::bad_alloc();
    ptr.reset(p);
    size = bytes;
}

void CensusPlanes::reset(int w, int h, int win, int row_begin, int row_end, bool mirror) {
    width = w;
    height = h;
    window = win;
    row0 = row_begin;
    rows = std::max(0, row_end - row_begin);
    planes = census_bytes(win);
    mirrored = mirror;
    pitch = (size_t(w) + 256 + kMaxLanes + 63) & ~size_t(63);
    storage.resize(std::max<size_t>(1, size_t(rows) * planes * pitch));
}

void census_planes(const uint8_t* image, size_t stride, int width, int height, int window, int row_begin,
                   int row_end, bool mirrored, CensusPlanes& out) {
    out.reset(width, height, window, row_begin, row_end, mirrored);
    HWY_DYNAMIC_DISPATCH(CensusRows)(image, stride, &out);
}

namespace {
Pool<AlignedBytes> g_tbufs;  // T rows of aggregate_rows
}

void aggregate_rows(const CensusPlanes& left, const CensusPlanes& right, const AggregationParams& p, int row_begin,
                    int row_end, uint8_t* out) {
    if (row_end <= row_begin) return;
    // room for the widest target: (W + 2) T vectors of round_up(D, 64) bytes, twice
    const size_t stride = (size_t(p.disparities) + kMaxLanes - 1) / kMaxLanes * kMaxLanes;
    auto tbuf = g_tbufs.take();
    tbuf->resize(2 * size_t(left.width + 2) * stride);
    HWY_DYNAMIC_DISPATCH(AggregateRows)(&left, &right, &p, row_begin, row_end, out, tbuf->data());
}

std::vector<int64_t> compiled_targets() {
    std::vector<int64_t> out;
    for (int64_t t = HWY_TARGETS; t != 0; t &= t - 1) out.push_back(t & -t);
    return out;
}

int64_t dispatched_target() { return HWY_DYNAMIC_DISPATCH(TargetOf)(); }

const char* target_name(int64_t target) { return hwy::TargetName(target); }

void quarter_sum(const uint8_t* a, const uint8_t* b, const uint8_t* c, const uint8_t* e, size_t n, uint8_t* out) {
    HWY_DYNAMIC_DISPATCH(QuarterSumLanes)(a, b, c, e, n, out);
}

}  // namespace kernel
}  // namespace svp
#endif  // HWY_ONCE
