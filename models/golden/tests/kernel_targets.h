#pragma once
// Runs a test once per SIMD target of the kernel (sgm_kernel.h) that this
// CPU executes (SCALAR, SSSE3, SSE4, AVX2, AVX3, AVX3_DL on x86), forcing the
// dispatch to that target with Highway's hwy::SetSupportedTargetsForTest, so
// a bug in one target's code fails that target's test and no other.
//   class MySuite : public svp::test::KernelTarget {};
//   TEST_P(MySuite, Case) { ... }
//   SVP_FOR_EACH_KERNEL_TARGET(MySuite);
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>
#include <hwy/targets.h>

#include "svp/golden/sgm_kernel.h"

namespace svp::test {

inline std::vector<int64_t> runnable_kernel_targets() {
    const int64_t cpu = hwy::SupportedTargets();
    std::vector<int64_t> out;
    for (int64_t t : svp::kernel::compiled_targets())
        if (cpu & t) out.push_back(t);
    return out;
}

class KernelTarget : public testing::TestWithParam<int64_t> {
protected:
    void SetUp() override {
        hwy::SetSupportedTargetsForTest(GetParam());
        // the forcing itself is checked: otherwise every instance could run the same target
        ASSERT_EQ(svp::kernel::dispatched_target(), GetParam())
            << "the dispatch runs " << svp::kernel::target_name(svp::kernel::dispatched_target()) << ", not "
            << svp::kernel::target_name(GetParam());
    }
    void TearDown() override { hwy::SetSupportedTargetsForTest(0); }
};

inline std::string kernel_target_name(const testing::TestParamInfo<int64_t>& info) {
    return svp::kernel::target_name(info.param);
}

}  // namespace svp::test

#define SVP_FOR_EACH_KERNEL_TARGET(suite)                                                        \
    INSTANTIATE_TEST_SUITE_P(Targets, suite, testing::ValuesIn(svp::test::runnable_kernel_targets()), \
                             svp::test::kernel_target_name)
