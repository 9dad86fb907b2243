// stereo_vp._core: the golden models (SPEC 1-7) on numpy arrays, through
// pybind11. The Python package (python/stereo_vp/__init__.py) wraps these
// with keyword arguments; run() is pure Python (one child process per run,
// because SystemC elaborates once per process).
//
// Arrays come in as they are: a wrong dtype or shape is refused (ValueError),
// never converted; a strided array is copied to a C-contiguous one (its values
// unchanged). The GIL is released while the golden models compute.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <opencv2/core.hpp>

#include "apps/match.h"  // apps/: the one entry point `stereo-vp match` uses
#include "svp/golden/error.h"
#include "svp/golden/eval.h"
#include "svp/golden/image_io.h"
#include "svp/golden/remap.h"

namespace py = pybind11;

namespace {

[[noreturn]] void bad(const std::string& msg) { throw py::value_error(msg); }

std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// `obj` as a C-contiguous array of element type T with `ndim` dimensions:
// refused when it is not a numpy array of exactly that dtype; copied only
// when its memory is strided.
template <class T>
py::array_t<T, py::array::c_style> array_arg(const py::handle& obj, const std::string& what, int ndim,
                                             const char* dtype_name) {
    if (!py::isinstance<py::array>(obj))
        throw py::type_error(what + ": expected a numpy array, got " +
                             std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
    const auto a = py::reinterpret_borrow<py::array>(obj);
    if (a.ndim() != ndim)
        bad(what + ": expected a " + std::to_string(ndim) + "-D array, got shape " + shape_text(a));
    if (!py::isinstance<py::array_t<T>>(a))
        bad(what + ": expected dtype " + dtype_name + ", got " + std::string(py::str(a.dtype())));
    return py::array_t<T, py::array::c_style>::ensure(a);
}

// A 2-D image argument as a cv::Mat header over the array's memory (`keep`
// holds the array alive).
template <class T>
cv::Mat image_arg(const py::handle& obj, const std::string& what, const char* dtype_name, int cv_type,
                  py::array_t<T, py::array::c_style>& keep) {
    keep = array_arg<T>(obj, what, 2, dtype_name);
    return cv::Mat(int(keep.shape(0)), int(keep.shape(1)), cv_type, const_cast<T*>(keep.data()));
}

// A cv::Mat result handed to numpy without a copy: the capsule owns it.
py::array to_numpy(cv::Mat m) {
    if (!m.isContinuous()) m = m.clone();
    auto* owner = new cv::Mat(std::move(m));
    py::capsule free_when_done(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
    const py::ssize_t rows = owner->rows, cols = owner->cols, ch = owner->channels();
    const py::ssize_t esz = py::ssize_t(owner->elemSize1());
    std::vector<py::ssize_t> shape{rows, cols}, strides{py::ssize_t(owner->step[0]), esz * ch};
    if (ch > 1) {
        shape.push_back(ch);
        strides.push_back(esz);
    }
    py::dtype dt = owner->depth() == CV_8U    ? py::dtype::of<uint8_t>()
                   : owner->depth() == CV_16S ? py::dtype::of<int16_t>()
                   : owner->depth() == CV_16U ? py::dtype::of<uint16_t>()
                   : owner->depth() == CV_32F ? py::dtype::of<float>()
                                              : throw std::logic_error("to_numpy: unexpected matrix type");
    return py::array(dt, shape, strides, owner->data, free_when_done);
}

py::array match(const py::object& left, const py::object& right, const std::vector<std::string>& sets,
                unsigned threads) {
    py::array_t<uint8_t, py::array::c_style> kl, kr;
    const cv::Mat l = image_arg<uint8_t>(left, "left", "uint8", CV_8UC1, kl);
    const cv::Mat r = image_arg<uint8_t>(right, "right", "uint8", CV_8UC1, kr);
    if (l.size() != r.size())
        bad("left is " + size_text(l.cols, l.rows) + " but right is " + size_text(r.cols, r.rows) +
            " (width x height)");
    cv::Mat d;
    {
        py::gil_scoped_release nogil;
        d = svp::cli::match_disparity(l, r, sets, threads);
    }
    return to_numpy(std::move(d));
}

// The sgm.* KEY=VALUE list checked as match would check it (keys, values, ranges), for a
// 4096x4096 image (what depends on the size is checked again by match): StereoMGM_create
// refuses bad parameters when it is made, not at compute().
void check_sgm(const std::vector<std::string>& sets) { (void)svp::cli::sgm_config_from_sets(sets, 4096, 4096); }

// SPEC 7: map1 = (xi, yi) per output pixel (CV_16SC2), map2 = fy*32 + fx.
py::array remap(const py::object& image, const py::object& map1, const py::object& map2, const std::string& arithmetic) {
    const svp::RemapArithmetic a = svp::remap_arithmetic_from(arithmetic);
    py::array_t<uint8_t, py::array::c_style> ki;
    const cv::Mat src = image_arg<uint8_t>(image, "image", "uint8", CV_8UC1, ki);
    const auto m1 = array_arg<int16_t>(map1, "map1", 3, "int16");
    if (m1.shape(2) != 2) bad("map1: expected shape (height, width, 2) of (x, y), got " + shape_text(m1));
    py::array_t<uint16_t, py::array::c_style> k2;
    const cv::Mat m2 = image_arg<uint16_t>(map2, "map2", "uint16", CV_16UC1, k2);
    const int h = int(m1.shape(0)), w = int(m1.shape(1));
    if (m2.rows != h || m2.cols != w)
        bad("map2 is " + size_text(m2.cols, m2.rows) + " but map1 is " + size_text(w, h) + " (width x height)");
    if (src.rows != h || src.cols != w)
        bad("map is " + size_text(w, h) + " but image is " + size_text(src.cols, src.rows) + " (width x height)");
    // An interpolation index is fy*32 + fx with fx, fy in [0, 31]: a larger
    // value is no position (OpenCV and the golden model would mask it).
    for (int y = 0; y < h; ++y) {
        const uint16_t* row = m2.ptr<uint16_t>(y);
        for (int x = 0; x < w; ++x)
            if (row[x] >= 1024)
                bad("map2 holds " + std::to_string(row[x]) + " at (x=" + std::to_string(x) + ", y=" +
                    std::to_string(y) + "): interpolation indices are fy*32 + fx < 1024");
    }
    svp::FixedMap map;
    map.map1 = cv::Mat(h, w, CV_16SC2, const_cast<int16_t*>(m1.data()));
    map.map2 = m2;
    cv::Mat out;
    {
        py::gil_scoped_release nogil;
        out = svp::remap_fixed(src, map, a);
    }
    return to_numpy(std::move(out));
}

py::tuple load_map(const std::string& path, int width, int height) {
    svp::FixedMap m;
    {
        py::gil_scoped_release nogil;
        m = svp::load_map(path, width, height);
    }
    return py::make_tuple(to_numpy(m.map1), to_numpy(m.map2));
}

// The same numbers and names as `stereo-vp eval --json` (bad_<T>_pct with T
// printed as %g), unrounded.
py::dict eval(const py::object& disparity, const py::object& gt, double gt_scale, const py::object& mask, int x_min,
              const std::vector<double>& thresholds) {
    py::array_t<uint8_t, py::array::c_style> kd, km;
    const cv::Mat d = image_arg<uint8_t>(disparity, "disparity", "uint8", CV_8UC1, kd);
    if (!py::isinstance<py::array>(gt)) array_arg<uint8_t>(gt, "gt", 2, "uint8");  // the TypeError
    const auto ga = py::reinterpret_borrow<py::array>(gt);
    cv::Mat g;
    py::array_t<uint8_t, py::array::c_style> kg8;
    py::array_t<uint16_t, py::array::c_style> kg16;
    py::array_t<float, py::array::c_style> kg32;
    if (ga.ndim() == 2 && py::isinstance<py::array_t<uint16_t>>(ga))
        g = image_arg<uint16_t>(ga, "gt", "uint16", CV_16UC1, kg16);
    else if (ga.ndim() == 2 && py::isinstance<py::array_t<float>>(ga))
        g = image_arg<float>(ga, "gt", "float32", CV_32FC1, kg32);
    else if (ga.ndim() == 2 && !py::isinstance<py::array_t<uint8_t>>(ga))
        bad("gt: expected dtype uint8, uint16 or float32, got " + std::string(py::str(ga.dtype())));
    else
        g = image_arg<uint8_t>(ga, "gt", "uint8", CV_8UC1, kg8);
    svp::EvalOptions o;
    o.gt_scale = gt_scale;
    o.x_min = x_min;
    o.thresholds = thresholds;
    if (!mask.is_none()) o.mask = image_arg<uint8_t>(mask, "mask", "uint8 (or bool)", CV_8UC1, km);
    svp::EvalResult r;
    {
        py::gil_scoped_release nogil;
        r = svp::evaluate(d, g, o);
    }
    if (r.pixels == 0) bad("gt: no pixel has known ground truth (value > 0) inside the mask at x >= x_min");
    py::dict out;
    out["pixels"] = r.pixels;
    out["rmse"] = r.rmse;
    out["invalid"] = r.invalid;
    for (size_t i = 0; i < thresholds.size(); ++i) {
        char key[64];
        std::snprintf(key, sizeof key, "bad_%g_pct", thresholds[i]);
        out[key] = r.bad_pct[i];
    }
    return out;
}

// As the command line reads its inputs: `--left/--right` as 8-bit grey (SPEC 1:
// IMREAD_GRAYSCALE), `--gt`/`--mask` unchanged (one channel, 8 or 16 bits).
py::array read_image(const std::string& path, bool unchanged) {
    cv::Mat m;
    {
        py::gil_scoped_release nogil;
        m = unchanged ? svp::read_unchanged(path) : svp::read_grey(path);
    }
    return to_numpy(std::move(m));
}

// Lossless PNG/PGM through a temporary file renamed into place, as the tool writes.
void write_image(const std::string& path, const py::object& image) {
    py::array_t<uint8_t, py::array::c_style> k8;
    py::array_t<uint16_t, py::array::c_style> k16;
    cv::Mat m;
    if (py::isinstance<py::array_t<uint16_t>>(image))
        m = image_arg<uint16_t>(image, "image", "uint16", CV_16UC1, k16);
    else
        m = image_arg<uint8_t>(image, "image", "uint8 (or uint16)", CV_8UC1, k8);
    py::gil_scoped_release nogil;
    svp::write_image(path, m);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() = "stereo-vp golden models on numpy arrays (see the stereo_vp package)";
    // Bad input: the one-line message the command line prints, as ValueError.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const svp::Error& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });
    m.def("match", &match, py::arg("left"), py::arg("right"), py::arg("sets"), py::arg("threads"),
          "disparity of a rectified pair; sets = ['sgm.KEY=VALUE', ...] as `stereo-vp match --set`");
    m.def("check_sgm", &check_sgm, py::arg("sets"));
    m.def("remap", &remap, py::arg("image"), py::arg("map1"), py::arg("map2"), py::arg("arithmetic"));
    m.def("load_map", &load_map, py::arg("path"), py::arg("width"), py::arg("height"));
    m.def("eval", &eval, py::arg("disparity"), py::arg("gt"), py::arg("gt_scale"), py::arg("mask"),
          py::arg("x_min"), py::arg("thresholds"));
    m.def("read_image", &read_image, py::arg("path"), py::arg("unchanged"));
    m.def("write_image", &write_image, py::arg("path"), py::arg("image"));
}
