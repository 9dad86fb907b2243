// The reference-data commands end to end: `stereo-vp agreement` and
// `stereo-vp accuracy` (one JSON document on stdout with --json, figures that
// follow from the board profile), `--profile` on match, and their bad input
// (exit 2, one line naming the problem).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include "svp/golden/disparity.h"
#include "svp/golden/image_io.h"

namespace fs = std::filesystem;

namespace {

const std::string kRef = std::string(SVP_SHARED_DIR) + "/reference";

#define NEED_REFERENCE()                                                                   \
    if (!fs::is_directory(kRef + "/fpga/outputs") || !fs::is_directory(kRef + "/middlebury")) \
    GTEST_SKIP() << kRef << " is absent (the shared/ folder)"

std::string tmp(const std::string& name) { return std::string(SVP_TEST_TMP) + "/" + std::to_string(getpid()) + "_" + name; }

std::string slurp(const std::string& p) {
    std::ifstream f(p);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

struct Result {
    int rc;
    std::string out, err;
};
Result cli(const std::string& args) {
    const std::string o = tmp("stdout"), e = tmp("stderr");
    const int status = std::system((std::string("'") + SVP_STEREO_VP + "' " + args + " > '" + o + "' 2> '" + e + "'").c_str());
    Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(o), slurp(e)};
    fs::remove(o);
    fs::remove(e);
    return r;
}

int lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

}  // namespace

TEST(ReferenceCommands, AgreementTeddyJsonAndDifferenceImage) {
    NEED_REFERENCE();
    const std::string out = tmp("agree");
    const Result r = cli("agreement --only teddy_7sr_7ws.png --json --out '" + out + "'");
    ASSERT_EQ(r.rc, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);  // exactly one document
    ASSERT_EQ(j["dumps"].size(), 1u);
    const auto& d = j["dumps"][0];
    const double spec = d["spec"]["all"]["eq_pct"], board = d["board"]["all"]["eq_pct"];
    // the board profile's options together: far closer to the board than the SPEC
    EXPECT_GT(board, spec + 20);
    EXPECT_GT(board, 80);
    EXPECT_GT(d["board"]["interior"]["eq_pct"].get<double>(), d["board"]["x<100"]["eq_pct"].get<double>());
    const cv::Mat img = cv::imread(d["difference_image"].get<std::string>());
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(img.cols, 3 * 640);
    EXPECT_TRUE(fs::is_regular_file(out + "/agreement.md"));
    fs::remove_all(out);
}

// The board profile's deterministic rules of stops 31 and 32 (docs/fidelity.md
// 7.11, 7.12, 7.13) against the board's own records: on every dump, with its
// build keys, the board row agrees better with it than the same row with the
// rule at its SPEC value; with sgm.top_pad = wrap the share of the board's salt
// the model misses falls on every D = 92 dump. The 8-bit S (sgm.sum_bits) acts
// only where a wrapped T_q(d_last) enters the sum: on the P1 = 1 build no such
// sum comes out small, so that dump is the same pixel for pixel, and the one
// build with an exact S in its keys (books_80sr) is unchanged by construction.
TEST(ReferenceCommands, BoardRulesAgreeBetterOnEveryDump) {
    NEED_REFERENCE();
    const Result w = cli("agreement --json");
    ASSERT_EQ(w.rc, 0) << w.err;
    const nlohmann::json jw = nlohmann::json::parse(w.out)["dumps"];
    ASSERT_GE(jw.size(), 9u);
    for (const std::string off : {"sgm.top_pad=spec", "sgm.near_lag=false", "sgm.sum_bits=0"}) {
        const Result s = cli("agreement --json --set " + off);
        ASSERT_EQ(s.rc, 0) << s.err;
        const nlohmann::json js = nlohmann::json::parse(s.out)["dumps"];
        ASSERT_EQ(jw.size(), js.size());
        for (size_t i = 0; i < jw.size(); ++i) {
            const std::string f = jw[i]["file"];
            ASSERT_EQ(f, js[i]["file"].get<std::string>());
            const double on = jw[i]["board"]["all"]["eq_pct"], spec = js[i]["board"]["all"]["eq_pct"];
            const std::string keys = jw[i]["board_keys"];
            if (off == "sgm.sum_bits=0" && (keys.find("sgm.sum_bits=0") != std::string::npos ||
                                            keys.find("sgm.p1=1 ") != std::string::npos)) {
                EXPECT_EQ(on, spec) << f << ": " << keys;
                continue;
            }
            EXPECT_GT(on, spec + 0.03) << f << ": board profile " << on << " %, with " << off << " " << spec << " %";
            if (off == "sgm.top_pad=spec" && jw[i]["build"].get<std::string>().rfind("D=92", 0) == 0) {
                EXPECT_LT(jw[i]["board"]["salt_pct"].get<double>(), js[i]["board"]["salt_pct"].get<double>()) << f;
            }
        }
    }
}

// sgm.argmin_visible is fitted per build (apps/reference_data.cpp, docs/fidelity.md
// 7.15): every dump agrees better with its build's value than with the other one.
TEST(ReferenceCommands, ArgminVisibleIsEachBuildsOwn) {
    NEED_REFERENCE();
    nlohmann::json by[2];
    for (int v = 0; v < 2; ++v) {
        const Result r = cli(std::string("agreement --json --set sgm.argmin_visible=") + (v ? "true" : "false"));
        ASSERT_EQ(r.rc, 0) << r.err;
        by[v] = nlohmann::json::parse(r.out)["dumps"];
    }
    const Result own = cli("agreement --json");
    ASSERT_EQ(own.rc, 0) << own.err;
    const nlohmann::json jo = nlohmann::json::parse(own.out)["dumps"];
    ASSERT_GE(jo.size(), 9u);
    int without = 0;
    for (size_t i = 0; i < jo.size(); ++i) {
        const std::string keys = jo[i]["board_keys"], f = jo[i]["file"];
        const bool build = keys.find("sgm.argmin_visible=true") != std::string::npos;
        without += !build;
        const double mine = by[build][i]["board"]["all"]["eq_pct"];
        const double other = by[!build][i]["board"]["all"]["eq_pct"];
        EXPECT_EQ(mine, jo[i]["board"]["all"]["eq_pct"].get<double>()) << f;  // --set of the build's own value: no change
        EXPECT_GT(mine, other + 0.03) << f << ": " << keys;
    }
    EXPECT_EQ(without, 2);  // teddy_7sr_7ws and books_7sr_5wins
}

// The board row of `agreement` is `match --profile board` with the keys it names.
TEST(ReferenceCommands, AgreementBoardRowIsMatchWithItsKeys) {
    NEED_REFERENCE();
    const Result r = cli("agreement --only teddy_7sr_7ws_p1_1 --json");
    ASSERT_EQ(r.rc, 0) << r.err;
    const nlohmann::json d = nlohmann::json::parse(r.out)["dumps"][0];
    const std::string png = tmp("match.png");
    const Result m = cli("match --left '" + kRef + "/fpga/inputs/teddy_left.ppm' --right '" + kRef +
                         "/fpga/inputs/teddy_right.ppm' " + d["board_keys"].get<std::string>() + " --out '" + png + "'");
    ASSERT_EQ(m.rc, 0) << m.err;
    const cv::Mat got = svp::read_unchanged(png), fpga = svp::read_unchanged(kRef + "/fpga/outputs/" + d["file"].get<std::string>());
    long eq = 0;
    for (int y = 0; y < got.rows; ++y)
        for (int x = 0; x < got.cols; ++x) eq += got.at<uint8_t>(y, x) == fpga.at<uint8_t>(y, x);
    EXPECT_NEAR(100.0 * eq / double(got.total()), d["board"]["all"]["eq_pct"].get<double>(), 1e-9);
    fs::remove(png);
}

// `accuracy --json`: the protocol search and the scene table; then `accuracy
// --set` (the arithmetic knobs): the models change, the protocol (found with
// the models at their defaults) does not, so the figures compare. (One test:
// the default run is the slowest command of the suite under ASan, ~50 s, and
// both halves read it.)
TEST(ReferenceCommands, AccuracySearchJsonAndSetKeepsTheProtocol) {
    NEED_REFERENCE();
    const Result d = cli("accuracy --json"), k = cli("accuracy --json --set sgm.cost_bits=5 --set sgm.paths=l+t");
    ASSERT_EQ(d.rc, 0) << d.err;
    ASSERT_EQ(k.rc, 0) << k.err;
    const nlohmann::json jd = nlohmann::json::parse(d.out), jk = nlohmann::json::parse(k.out);
    // the search: 48 protocols, sorted, its head the reported best; every scene's
    // model figure in the table is the best protocol's
    EXPECT_EQ(jd["search"].size(), 48u);
    ASSERT_EQ(jd["scenes"].size(), 5u);
    double prev = -1;
    for (const auto& t : jd["search"]) {
        const double v = std::min(t["distance_pct"]["spec"].get<double>(), t["distance_pct"]["board"].get<double>());
        EXPECT_GE(v, prev);
        prev = v;
    }
    EXPECT_EQ(jd["best"]["name"], jd["search"][0]["name"]);
    for (const auto& s : jd["scenes"]) EXPECT_GT(s["model"]["pixels"].get<long>(), 100000);
    EXPECT_EQ(jk["sets"], nlohmann::json::array({"sgm.cost_bits=5", "sgm.paths=l+t"}));
    EXPECT_EQ(jk["best"]["name"], jd["best"]["name"]);
    EXPECT_EQ(jk["search"], jd["search"]);
    ASSERT_EQ(jk["scenes"].size(), jd["scenes"].size());
    int changed = 0;
    for (size_t i = 0; i < jd["scenes"].size(); ++i) {
        const auto &a = jd["scenes"][i], &b = jk["scenes"][i];
        EXPECT_EQ(a["sgbm"], b["sgbm"]);  // not a golden model: untouched
        changed += a["golden_spec"]["bad5_pct"] != b["golden_spec"]["bad5_pct"];
        changed += a["golden_board"]["bad5_pct"] != b["golden_board"]["bad5_pct"];
    }
    EXPECT_EQ(changed, int(2 * jd["scenes"].size()));
    const Result bad = cli("accuracy --json --set sgm.cost_bits=4");
    EXPECT_EQ(bad.rc, 2);
    EXPECT_EQ(lines(bad.err), 1) << bad.err;
    EXPECT_NE(bad.err.find("sgm.cost_bits = 4 is out of range [5, 8]"), std::string::npos) << bad.err;
}

TEST(ReferenceCommands, BadInputIsOneLineExit2) {
    NEED_REFERENCE();
    for (const std::string& args :
         {std::string("agreement --only no_such_dump"), std::string("accuracy --shared /nonexistent/shared"),
          "match --left '" + kRef + "/fpga/inputs/teddy_left.ppm' --right '" + kRef +
              "/fpga/inputs/teddy_right.ppm' --profile no_such_profile --out '" + tmp("never.png") + "'",
          std::string("agreement --only teddy_7sr_7ws.png --set sgm.edges=sideways")}) {
        const Result r = cli(args);
        EXPECT_EQ(r.rc, 2) << args << ": " << r.err;
        EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(tmp("never.png")));
    const std::string prof = tmp("bad_profile.yml");
    std::ofstream(prof) << "sgm:\n  edgez: stream\n";
    const Result r = cli("run --profile '" + prof + "' --frames 1");
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("sgm.edgez"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(prof), std::string::npos) << r.err;
    fs::remove(prof);
}
