#include <gtest/gtest.h>
#include "svp/golden/census.h"
#include "kernel_targets.h"

class Census : public svp::test::KernelTarget {};
SVP_FOR_EACH_KERNEL_TARGET(Census);

// Hand-worked 3x3 case: bit k set where the neighbour is strictly darker.
TEST_P(Census, HandWorked3x3) {
    cv::Mat img = (cv::Mat_<uint8_t>(3, 3) << 10, 50, 20,
                                              60, 30, 30,
                                              70, 5, 40);
    svp::CensusImage c = svp::census_transform(img, 3);
    // neighbours in raster order: 10 50 20 60 | 30 70 5 40 vs centre 30
    // < 30: 10 yes(b0), 50 no, 20 yes(b2), 60 no, 30 no (equal), 70 no, 5 yes(b6), 40 no
    EXPECT_EQ(c.at(1, 1).lo, (1u << 0) | (1u << 2) | (1u << 6));
    EXPECT_EQ(c.at(1, 1).hi, 0u);
    EXPECT_TRUE(c.valid(1, 1));
    EXPECT_FALSE(c.valid(0, 1));
    EXPECT_EQ(c.at(0, 0).lo, 0u);
}

TEST_P(Census, Window9UsesHighWord) {
    cv::Mat img(9, 9, CV_8UC1, cv::Scalar(0));
    img.at<uint8_t>(4, 4) = 1;  // every neighbour darker: 80 bits set
    svp::CensusImage c = svp::census_transform(img, 9);
    EXPECT_EQ(c.at(4, 4).lo, ~0ull);
    EXPECT_EQ(c.at(4, 4).hi, (1ull << 16) - 1);
}
