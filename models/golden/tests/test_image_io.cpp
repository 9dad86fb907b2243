// Image files: header sizes read without decoding, and the colour-mapped
// disparity companion (jet, scale bar) against OpenCV's own colour map.
#include <gtest/gtest.h>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"

namespace {

cv::Vec3b jet(int v) {
    cv::Mat one(1, 1, CV_8UC1, cv::Scalar(v)), c;
    cv::applyColorMap(one, c, cv::COLORMAP_JET);
    return c.at<cv::Vec3b>(0);
}

}  // namespace

TEST(ImageIo, ColourDisparityMapsValuesAndDrawsAScale) {
    cv::Mat d(200, 60, CV_8UC1, cv::Scalar(0));
    d(cv::Rect(0, 0, 20, 200)).setTo(91);  // the top of the scale for D = 92
    d(cv::Rect(20, 0, 20, 200)).setTo(45);
    const cv::Mat c = svp::colour_disparity(d, 91);
    ASSERT_EQ(c.rows, 200);
    ASSERT_GT(c.cols, 60 + 24);  // the image, then the bar and its labels
    EXPECT_EQ(c.at<cv::Vec3b>(5, 5), jet(255));                                 // 91 -> the top colour
    EXPECT_EQ(c.at<cv::Vec3b>(5, 25), jet(int(45 * 255.0 / 91 + 0.5)));        // scaled by 255 / D-1
    EXPECT_EQ(c.at<cv::Vec3b>(5, 45), cv::Vec3b(0, 0, 0));                      // invalid (0) is black
    // the bar: top row near the top colour, bottom near the bottom one
    const int bar_x = 60 + 8 + 12;
    EXPECT_LT(cv::norm(cv::Vec3d(c.at<cv::Vec3b>(14, bar_x)) - cv::Vec3d(jet(255))), 40);
    EXPECT_LT(cv::norm(cv::Vec3d(c.at<cv::Vec3b>(200 - 14, bar_x)) - cv::Vec3d(jet(0))), 40);
}

TEST(ImageIo, SizeFromTheHeaderAlone) {
    const std::string p = (std::filesystem::temp_directory_path() / ("svp_io_" + std::to_string(getpid()) + ".png")).string();
    svp::write_image(p, cv::Mat(7, 13, CV_8UC1, cv::Scalar(3)));
    EXPECT_EQ(svp::image_size(p), cv::Size(13, 7));
    std::filesystem::remove(p);
    EXPECT_THROW(svp::image_size(p), svp::Error);
}
