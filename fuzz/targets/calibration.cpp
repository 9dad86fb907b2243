// The calibration loader (`stereo-vp run --calib FILE`): maps_from_calibration
// (FileStorage image_width, image_height, M1/K1, D1, M2/K2, D2, R, T, then
// stereoRectify + initUndistortRectifyMap).
#include "../fuzz_common.h"
#include "filestorage.h"
#include "svp/golden/error.h"
#include "svp/golden/remap.h"

SVP_FUZZ_TARGET(calibration, nullptr) {
    const std::string path = svp::fuzz::write_input(svp::fuzz::filestorage_name("calib", data, size), data, size);
    if (!svp::fuzz::refusal_ok("calibration", [&] {
            const svp::StereoMaps maps = svp::maps_from_calibration(path);
            if (maps.left.map1.size() != maps.right.map1.size() || maps.left.map1.empty())
                throw svp::Error(path + ": no maps");
        }, path))
        return 0;
    svp::fuzz::note_accepted();
    return 0;
}
