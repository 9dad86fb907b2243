#include "svp/golden/remap.h"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <vector>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include "svp/golden/error.h"
#include "svp/golden/image_io.h"
#include "svp/golden/input_limits.h"

namespace svp {

const char* remap_arithmetic_name(RemapArithmetic a) { return a == RemapArithmetic::board ? "board" : "opencv"; }

RemapArithmetic remap_arithmetic_from(const std::string& name) {
    if (name == "board") return RemapArithmetic::board;
    if (name == "opencv") return RemapArithmetic::opencv;
    throw Error("remap.arithmetic = " + name + " is not one of board, opencv");
}

// SPEC 7. Both arithmetics read the four taps the same way (0 outside the
// frame) and differ only in how they combine them: the board's IP does the
// horizontal pass on each of the two rows, truncates each to 8 bits, then
// the vertical pass, truncated again (measured on both of the board's
// captures: every pixel); OpenCV sums the 2-D weights once and rounds.
void remap_rows(const cv::Mat& src, const FixedMap& map, int row_begin, int row_end, uint8_t* out,
                RemapArithmetic arithmetic) {
    CV_Assert(src.type() == CV_8UC1 && map.map1.type() == CV_16SC2 && map.map2.type() == CV_16UC1);
    const int sw = src.cols, sh = src.rows, w = map.width();
    auto pix = [&](int x, int y) -> int {
        return (x >= 0 && x < sw && y >= 0 && y < sh) ? src.at<uint8_t>(y, x) : 0;
    };
    const bool board = arithmetic == RemapArithmetic::board;
    for (int y = row_begin; y < row_end; ++y) {
        const cv::Vec2s* m1 = map.map1.ptr<cv::Vec2s>(y);
        const uint16_t* m2 = map.map2.ptr<uint16_t>(y);
        uint8_t* o = out + size_t(y - row_begin) * w;
        for (int x = 0; x < w; ++x) {
            const int xi = m1[x][0], yi = m1[x][1];
            const int idx = m2[x] & 1023;
            const int fx = idx & 31, fy = idx >> 5;
            const int p00 = pix(xi, yi), p01 = pix(xi + 1, yi), p10 = pix(xi, yi + 1), p11 = pix(xi + 1, yi + 1);
            if (board) {
                const int a = ((32 - fx) * p00 + fx * p01) >> 5;
                const int b = ((32 - fx) * p10 + fx * p11) >> 5;
                o[x] = uint8_t(((32 - fy) * a + fy * b) >> 5);
            } else {
                const int v = (32 - fx) * (32 - fy) * p00 + fx * (32 - fy) * p01 + (32 - fx) * fy * p10 + fx * fy * p11;
                o[x] = uint8_t((v + 512) >> 10);
            }
        }
    }
}

cv::Mat remap_fixed(const cv::Mat& src, const FixedMap& map, RemapArithmetic arithmetic) {
    cv::Mat out(map.height(), map.width(), CV_8UC1);
    remap_rows(src, map, 0, map.height(), out.data, arithmetic);
    return out;
}

FixedMap fixed_from_float(const cv::Mat& mapx, const cv::Mat& mapy) {
    FixedMap m;
    cv::convertMaps(mapx, mapy, m.map1, m.map2, CV_16SC2, false);
    return m;
}

// OpenCV 4.6's XML reader dereferences null on some malformed text (the 8
// bytes `<?xml n=` crashed `run --calib`: fuzz/regressions/calibration/
// xml-declaration-cut.xml), so XML is first checked well-formed by libxml2
// (no network, no entity substitution, no DTD), as the .hwh reader does.
static void check_xml(const std::string& text, const std::string& path, const std::string& what) {
    xmlDocPtr doc = xmlReadMemory(text.data(), int(text.size()), path.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR |
                                                                                         XML_PARSE_NOWARNING);
    if (!doc) {
        const xmlError* e = xmlGetLastError();
        throw Error(path + ": not a readable OpenCV FileStorage " + what + " (malformed XML" +
                    (e ? ", line " + std::to_string(e->line) : std::string()) + ")");
    }
    xmlFreeDoc(doc);
}

// OpenCV 4.6's YAML reader (persistence_yml.cpp, YAMLParser::parse) never
// returns on some malformed text. When a document's top-level collection ends
// (at a line left of its keys, or at `...`), parse() steps over 3 characters
// without looking at them, expecting `---` or `...`, and its loop between
// documents then spins without moving on a '-' that does not start `---`:
// ` a: 1` / `abc-` / `r` loops for ever (fuzz/regressions/map/
// yaml-line-dedented-loops.yml; calibration/yaml-document-end-skips-3.yml).
// So the text is walked here the way parse() walks it between documents, and
// refused where it would loop, or where a line left of the keys is not `---`
// or `...` (a YAML error that OpenCV would loop on or ignore). Inside a
// document nothing loops; a document in flow style ({...} / [...]) must be
// the file's last text. Where OpenCV itself would stop with an error the walk
// ends and OpenCV's refusal follows.
static void check_yaml(const std::string& text, const std::string& path, const std::string& what) {
    std::vector<std::string_view> lines;  // as FileStorage's gets() returns them
    for (size_t pos = 0; pos < text.size();) {
        size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        lines.emplace_back(text.data() + pos, end - pos);
        pos = end + 1;
    }
    const size_t n = lines.size();
    auto refuse = [&](size_t line, const std::string& why) {
        throw Error(path + ": not a readable OpenCV FileStorage " + what + " (line " + std::to_string(line + 1) + " " + why +
                    ")");
    };
    struct Pos {
        size_t line = 0, col = 0;
    };
    // skipSpaces: to the next character that is not a space, in a comment or
    // after a line's end ('\r' and NUL end a line's text too); -1 at the end
    // of the text, -2 on a character OpenCV refuses there (a tab, a control character below 0x20).
    auto next = [&](Pos& p) -> int {
        for (; p.line < n; ++p.line, p.col = 0) {
            const std::string_view l = lines[p.line];
            while (p.col < l.size() && l[p.col] == ' ') ++p.col;
            if (p.col >= l.size() || l[p.col] == '#' || l[p.col] == '\r' || l[p.col] == '\0') continue;
            const unsigned char c = static_cast<unsigned char>(l[p.col]);
            return c < 0x20 ? -2 : c;  // OpenCV's cv_isprint: any byte >= ' '
        }
        return -1;
    };
    auto at = [&](const Pos& p, const char* s3) { return lines[p.line].substr(p.col, 3) == s3; };
    Pos p;
    for (bool first = true;; first = false) {
        // between documents: directives, `---`; the first document may start without it
        for (;;) {
            const int c = next(p);
            if (c < 0) return;
            if (c == '%') {
                ++p.line, p.col = 0;
                continue;
            }
            if (c == '-') {
                if (at(p, "---")) p.col += 3;
                else if (!first) refuse(p.line, "has '-' where a document's '---' must be");
                break;
            }
            // a later document must start with `---` (OpenCV: "must start with '---'"; on the last
            // line it parses what is there and stops)
            if (!first) return;
            if (!(std::isalnum(c) || c == '_') && p.line + 1 != n) return;  // OpenCV: "Invalid or unsupported syntax"
            break;
        }
        const int c = next(p);
        if (c < 0) return;
        if (at(p, "...")) {  // an empty document
            if (p.line + 1 == n) return;
            p.col += 3;
            continue;
        }
        const size_t root_line = p.line, indent = p.col;
        Pos q{root_line + 1, 0};
        if (c == '{' || c == '[') {
            if (next(q) != -1) refuse(root_line, "starts a flow-style document ({...} or [...]) that is not the file's last text");
            return;
        }
        // the top-level collection ends at a line left of its keys, or at `...` in their column
        int e;
        while ((e = next(q)) >= 0 && !(q.col < indent || (q.col == indent && at(q, "...")))) ++q.line, q.col = 0;
        if (e < 0) return;
        if (!at(q, "---") && !at(q, "...")) refuse(q.line, "is indented less than the top-level keys");
        if (q.line + 1 == n) return;  // OpenCV stops at the last line
        p = q;
        p.col += 3;
    }
}

// A FileStorage file (YAML, XML or JSON) opened from its text, after the
// size and nesting checks (OpenCV's parsers recurse: 10^5 '[' overflowed the
// stack, issue 11). Also avoids FileStorage::open's own stderr line for a
// missing file: the command line promises one line naming the problem.
static cv::FileStorage open_storage(const std::string& path, const std::string& what) {
    const std::string text = read_text_file(path, limits::kFileStorageBytes, what);
    check_nesting(text, path);
    // text starting with '<' is XML (checked by libxml2), with '{' JSON (OpenCV's JSON reader
    // has not looped in any fuzz run); the rest is walked as YAML
    const size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '<') check_xml(text, path, what);
    else if (first != std::string::npos && text[first] != '{') check_yaml(text, path, what);
    cv::FileStorage fs;
    try {
        if (!fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY))
            throw Error(path + ": not a readable OpenCV FileStorage " + what);
        // fs["key"] asserts that every top-level node is a map (a YAML file
        // whose top level is a sequence threw OpenCV's own text)
        for (int k = 0; k < 64; ++k) {
            const cv::FileNode r = fs.root(k);
            if (r.empty() && k > 0) break;
            if (!r.isMap() && !r.isNone())
                throw Error(path + ": not an OpenCV FileStorage " + what + " (its top level is not a map of keys)");
        }
    } catch (const cv::Exception&) {
        throw Error(path + ": not a readable OpenCV FileStorage " + what);
    } catch (const Error&) {
        throw;
    } catch (const std::exception&) {
        // OpenCV 4.6's parsers also throw std::length_error on some malformed
        // keys (fuzz/regressions/calibration/key-length-error.yml)
        throw Error(path + ": not a readable OpenCV FileStorage " + what);
    }
    return fs;
}

static void check_map_size(const cv::Mat& m, const std::string& path) {
    if (m.dims != 2 || m.cols > limits::kImageSide || m.rows > limits::kImageSide)
        throw Error(path + ": map of " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + " is larger than " +
                    std::to_string(limits::kImageSide) + " a side");
}

static FixedMap from_pair(const cv::Mat& a, const cv::Mat& b, const std::string& path) {
    if (a.empty()) throw Error(path + ": no map1/rmap0 matrix");
    check_map_size(a, path);
    if (!b.empty()) check_map_size(b, path);
    FixedMap m;
    if (a.type() == CV_16SC2) {
        m.map1 = a;
        if (b.empty()) m.map2 = cv::Mat::zeros(a.size(), CV_16UC1);
        else if (b.type() == CV_16UC1 && b.size() == a.size()) m.map2 = b;
        else throw Error(path + ": map2/rmap1 must be CV_16UC1 of the same size as map1");
    } else if (a.channels() == 1 && !b.empty() && b.size() == a.size() && b.type() == a.type()) {
        if (a.depth() == CV_32F) {
            if (!cv::checkRange(a) || !cv::checkRange(b)) throw Error(path + ": map holds NaN or infinite positions");
            return fixed_from_float(a, b);
        }
        if (a.depth() != CV_16U && a.depth() != CV_16S)
            throw Error(path + ": unsupported map element type");
        // Two integer maps (x, y) with no fractions, as in the ELP files.
        cv::Mat xs, ys;
        a.convertTo(xs, CV_16S);
        b.convertTo(ys, CV_16S);
        cv::merge(std::vector<cv::Mat>{xs, ys}, m.map1);
        m.map2 = cv::Mat::zeros(a.size(), CV_16UC1);
    } else if (a.type() == CV_32FC2) {
        if (!cv::checkRange(a)) throw Error(path + ": map holds NaN or infinite positions");
        return fixed_from_float(a);
    } else {
        throw Error(path + ": maps must be CV_16SC2 + CV_16UC1, two CV_32FC1 or two integer maps");
    }
    return m;
}

// A matrix node, read only when it is one (FileNode >> Mat on a string or a
// malformed node throws OpenCV's own text, naming no file).
static cv::Mat read_matrix(const cv::FileStorage& fs, const char* key, const std::string& path) {
    const cv::FileNode n = fs[key];
    if (n.empty() || n.isNone()) return {};
    if (!n.isMap()) throw Error(path + ": " + key + " is not a matrix");
    // OpenCV allocates rows x cols before it reads the data: a stray byte in
    // `cols:` asked for 64 GB (fuzz/regressions/map/cols-garbage-allocates-64GB.yml).
    // So the declared shape is checked first, and against the data's length.
    const cv::FileNode rows = n["rows"], cols = n["cols"], dt = n["dt"], data = n["data"];
    if (!rows.isInt() || !cols.isInt() || !dt.isString() || !(data.isSeq() || data.isString()))
        throw Error(path + ": " + key + " is not a well-formed matrix (rows, cols, dt, data)");
    const int r = int(rows), c = int(cols);
    if (r < 0 || c < 0 || r > limits::kImageSide || c > limits::kImageSide)
        throw Error(path + ": " + key + " declares " + std::to_string(r) + "x" + std::to_string(c) + ", more than " +
                    std::to_string(limits::kImageSide) + " a side");
    const std::string t = std::string(dt);
    size_t per = 0, count = 0;  // values per element: "2s" = 2, "ff" = 2, "3d" = 3 (OpenCV's dt)
    for (char ch : t) {
        if (ch >= '0' && ch <= '9') count = std::min<size_t>(count * 10 + size_t(ch - '0'), 1024);
        else per += count ? count : 1, count = 0;
    }
    if (per == 0 || per > 512) throw Error(path + ": " + key + " has an unknown element type '" + t + "'");
    // (base64 data, a string, is sized by OpenCV from the bounded shape above)
    if (data.isSeq() && size_t(data.size()) != size_t(r) * size_t(c) * per)
        throw Error(path + ": " + key + " declares " + std::to_string(r) + "x" + std::to_string(c) + " (" + t + ") but holds " +
                    std::to_string(data.size()) + " values");
    cv::Mat m;
    try {
        n >> m;
    } catch (const std::exception&) {  // cv::Exception, and std::length_error on some malformed text
        throw Error(path + ": " + key + " is not a well-formed matrix");
    }
    return m;
}

bool is_ddr_map_path(const std::string& path) {
    return path.size() >= 4 && path.compare(path.size() - 4, 4, ".bin") == 0;
}

std::vector<uint32_t> load_ddr_map_words(const std::string& path, int width, int height) {
    if (width <= 0 || height <= 0 || width > limits::kImageSide || height > limits::kImageSide)
        throw Error(path + ": a .bin map needs the frame size it is for (got " + std::to_string(width) + "x" +
                    std::to_string(height) + ")");
    const size_t want = size_t(width) * size_t(height) * 4;
    const std::string bytes = read_text_file(path, limits::kFileStorageBytes, "map file");
    if (bytes.size() != want)
        throw Error(path + ": a board DDR map for " + std::to_string(width) + "x" + std::to_string(height) + " is " +
                    std::to_string(want) + " bytes (4 per pixel); this file has " + std::to_string(bytes.size()) + " bytes");
    std::vector<uint32_t> words(size_t(width) * size_t(height));
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    for (size_t i = 0; i < words.size(); ++i)  // little-endian, as the ARM wrote them into DDR
        words[i] = uint32_t(b[4 * i]) | uint32_t(b[4 * i + 1]) << 8 | uint32_t(b[4 * i + 2]) << 16 |
                   uint32_t(b[4 * i + 3]) << 24;
    return words;
}

FixedMap load_map(const std::string& path, int width, int height) {
    if (is_ddr_map_path(path)) {
        const std::vector<uint32_t> words = load_ddr_map_words(path, width, height);
        return map_from_ddr(words.data(), width, height);
    }
    cv::FileStorage fs = open_storage(path, "map file");
    cv::Mat a, b;
    if (!fs["map1"].empty()) {
        a = read_matrix(fs, "map1", path);
        b = read_matrix(fs, "map2", path);
    } else {
        a = read_matrix(fs, "rmap0", path);
        b = read_matrix(fs, "rmap1", path);
    }
    return from_pair(a, b, path);
}

void save_map(const std::string& path, const FixedMap& map) {
    std::string text;
    try {
        cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
        fs << "map1" << map.map1 << "map2" << map.map2;
        text = fs.releaseAndGetString();
    } catch (const cv::Exception&) {
        throw Error(path + ": cannot write map file");
    }
    write_text(path, text);  // checked write, renamed into place
}

static cv::Mat read_mat(const cv::FileStorage& fs, const char* a, const char* b, const std::string& path) {
    cv::Mat m = read_matrix(fs, a, path);
    if (m.empty() && b) m = read_matrix(fs, b, path);
    if (m.empty()) throw Error(path + ": calibration has no " + a);
    if (m.channels() != 1) throw Error(path + ": " + a + " must have one channel");
    m.convertTo(m, CV_64F);
    // every entry a finite number of sane size: NaN, inf or 1e300 rectified
    // every pixel from nowhere and gave an all-zero disparity (issue 11)
    for (int i = 0; i < int(m.total()); ++i) {
        const double v = m.at<double>(i);
        if (!std::isfinite(v) || std::fabs(v) > 1e7)
        {
            char b[48];
            std::snprintf(b, sizeof b, "%g", v);
            throw Error(path + ": " + a + " holds " + b + " (not a finite value of sane size)");
        }
    }
    return m;
}

static int read_dimension(const cv::FileStorage& fs, const char* key, const std::string& path) {
    const cv::FileNode n = fs[key];
    if (n.empty() || n.isNone()) throw Error(path + ": calibration has no " + key);
    if (!n.isInt()) throw Error(path + ": " + key + " is not a whole number");
    const int v = int(n);
    if (v < 16 || v > limits::kImageSide)
        throw Error(path + ": " + key + " = " + std::to_string(v) + " is out of range [16, " +
                    std::to_string(limits::kImageSide) + "]");
    return v;
}

static void check_shape(const cv::Mat& m, const char* key, int rows, int cols, const std::string& path) {
    if (m.rows != rows || m.cols != cols)
        throw Error(path + ": " + key + " is " + std::to_string(m.rows) + "x" + std::to_string(m.cols) + ", expected " +
                    std::to_string(rows) + "x" + std::to_string(cols));
}

static void check_camera(const cv::Mat& k, const char* key, const std::string& path, int w, int h) {
    check_shape(k, key, 3, 3, path);
    const double fx = k.at<double>(0, 0), fy = k.at<double>(1, 1), cx = k.at<double>(0, 2), cy = k.at<double>(1, 2);
    if (fx <= 0 || fy <= 0)
        throw Error(path + ": " + key + " has focal lengths fx = " + cv::format("%g", fx) + ", fy = " + cv::format("%g", fy) +
                    " (must be positive)");
    if (std::fabs(cx) > 4.0 * w || std::fabs(cy) > 4.0 * h)
        throw Error(path + ": " + key + " principal point (" + cv::format("%g", cx) + ", " + cv::format("%g", cy) +
                    ") is far outside the image");
    if (k.at<double>(1, 0) != 0 || k.at<double>(2, 0) != 0 || k.at<double>(2, 1) != 0 || k.at<double>(2, 2) != 1)
        throw Error(path + ": " + key + " is not a camera matrix (last row must be 0 0 1, [1][0] = 0)");
}

static void check_distortion(const cv::Mat& d, const char* key, const std::string& path) {
    const int n = int(d.total());
    if ((d.rows != 1 && d.cols != 1) || (n != 4 && n != 5 && n != 8 && n != 12 && n != 14))
        throw Error(path + ": " + key + " must be a vector of 4, 5, 8, 12 or 14 coefficients");
}

StereoMaps maps_from_calibration(const std::string& path) {
    cv::FileStorage fs = open_storage(path, "calibration file");
    const int w = read_dimension(fs, "image_width", path), h = read_dimension(fs, "image_height", path);
    cv::Mat k1 = read_mat(fs, "M1", "K1", path), d1 = read_mat(fs, "D1", nullptr, path);
    cv::Mat k2 = read_mat(fs, "M2", "K2", path), d2 = read_mat(fs, "D2", nullptr, path);
    cv::Mat r = read_mat(fs, "R", nullptr, path), t = read_mat(fs, "T", nullptr, path);
    check_camera(k1, "M1", path, w, h);
    check_camera(k2, "M2", path, w, h);
    check_distortion(d1, "D1", path);
    check_distortion(d2, "D2", path);
    if (r.total() == 3) {
        cv::Mat rm;
        cv::Rodrigues(r.reshape(1, 3), rm);
        r = rm;
    }
    check_shape(r, "R", 3, 3, path);
    if (cv::norm(r.t() * r, cv::Mat::eye(3, 3, CV_64F), cv::NORM_INF) > 1e-3 || cv::determinant(r) < 0)
        throw Error(path + ": R is not a rotation (R^T R != I)");
    if (t.total() != 3) throw Error(path + ": T must hold 3 values");
    if (cv::norm(t) == 0) throw Error(path + ": T is zero (the cameras are at one place)");
    cv::Mat r1, r2, p1, p2, q;
    const cv::Size size(w, h);
    StereoMaps maps;
    try {
        cv::stereoRectify(k1, d1, k2, d2, size, r, t, r1, r2, p1, p2, q, cv::CALIB_ZERO_DISPARITY, 0, size);
        if (!cv::checkRange(p1) || !cv::checkRange(p2) || !cv::checkRange(r1) || !cv::checkRange(r2))
            throw Error(path + ": the calibration gives no finite rectification");
        cv::initUndistortRectifyMap(k1, d1, r1, p1, size, CV_16SC2, maps.left.map1, maps.left.map2);
        cv::initUndistortRectifyMap(k2, d2, r2, p2, size, CV_16SC2, maps.right.map1, maps.right.map2);
    } catch (const cv::Exception& e) {
        throw Error(path + ": OpenCV cannot rectify with this calibration (" + e.err + ")");
    }
    // A calibration that rectifies (almost) every pixel from outside the raw
    // frame would give a black image and an all-zero disparity, exit 0.
    for (const FixedMap* m : {&maps.left, &maps.right}) {
        size_t inside = 0;
        for (int y = 0; y < h; ++y) {
            const cv::Vec2s* p = m->map1.ptr<cv::Vec2s>(y);
            for (int x = 0; x < w; ++x) inside += p[x][0] >= 0 && p[x][0] < w && p[x][1] >= 0 && p[x][1] < h;
        }
        if (inside * 2 < size_t(w) * h)
            throw Error(path + ": the " + std::string(m == &maps.left ? "left" : "right") + " rectification takes only " +
                        std::to_string(100 * inside / (size_t(w) * h)) + " % of its pixels from inside the raw frame");
    }
    return maps;
}

// [31:21] y, [20:10] x (unsigned 11-bit source position), [9:0] fy*32+fx:
// decoded from reference/board/elp640_*_rmap.bin (see README). The field is
// unsigned, so negative positions are clamped to 0 as the authors' driver did.
uint32_t pack_map_word(int16_t x, int16_t y, uint16_t frac_index) {
    auto field = [](int v) { return uint32_t(std::clamp(v, 0, 2047)); };
    return (field(y) << 21) | (field(x) << 10) | (frac_index & 0x3FFu);
}

void unpack_map_word(uint32_t w, int16_t& x, int16_t& y, uint16_t& frac_index) {
    y = int16_t(w >> 21);
    x = int16_t((w >> 10) & 0x7FFu);
    frac_index = uint16_t(w & 0x3FFu);
}

std::vector<uint32_t> map_to_ddr(const FixedMap& map) {
    std::vector<uint32_t> words(size_t(map.width()) * map.height());
    for (int y = 0; y < map.height(); ++y) {
        const cv::Vec2s* m1 = map.map1.ptr<cv::Vec2s>(y);
        const uint16_t* m2 = map.map2.ptr<uint16_t>(y);
        for (int x = 0; x < map.width(); ++x)
            words[size_t(y) * map.width() + x] = pack_map_word(m1[x][0], m1[x][1], m2[x]);
    }
    return words;
}

FixedMap map_from_ddr(const uint32_t* words, int width, int height) {
    FixedMap m;
    m.map1.create(height, width, CV_16SC2);
    m.map2.create(height, width, CV_16UC1);
    for (int y = 0; y < height; ++y) {
        cv::Vec2s* m1 = m.map1.ptr<cv::Vec2s>(y);
        uint16_t* m2 = m.map2.ptr<uint16_t>(y);
        for (int x = 0; x < width; ++x)
            unpack_map_word(words[size_t(y) * width + x], m1[x][0], m1[x][1], m2[x]);
    }
    return m;
}

}  // namespace svp
