// The process pool's children and their temporary files: a child killed with
// SIGKILL (a stopped sweep) cannot remove its own, so the pool gives them a
// TMPDIR of its own and removes it once they are reaped (issue 23: a stopped
// sweep under TSan left the built-in scene's calibration file behind).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "util/process_pool.h"
#include "util/temp_file.h"

namespace fs = std::filesystem;
using svp::ProcessPool;

namespace {

bool empty_dir(const fs::path& d) { return fs::is_directory(d) && fs::directory_iterator(d) == fs::directory_iterator(); }

// TMPDIR set to a fresh folder of the test's own for its scope, then the
// caller's again and the folder removed (also when an ASSERT returns early).
class ScopedTmpdir {
  public:
    explicit ScopedTmpdir(const std::string& stem)
        : base_(fs::temp_directory_path() / (stem + std::to_string(::getpid()))), had_(std::getenv("TMPDIR") != nullptr),
          saved_(had_ ? std::getenv("TMPDIR") : "") {
        fs::create_directories(base_);
        ::setenv("TMPDIR", base_.c_str(), 1);
    }
    ~ScopedTmpdir() {
        if (had_) ::setenv("TMPDIR", saved_.c_str(), 1);
        else ::unsetenv("TMPDIR");
        std::error_code ec;
        fs::remove_all(base_, ec);
    }
    const fs::path& base() const { return base_; }

  private:
    fs::path base_;
    bool had_;
    std::string saved_;
};

}  // namespace

TEST(ProcessPool, ChildrenTemporaryFilesGoWithThePoolEvenWhenKilled) {
    const ScopedTmpdir tmpdir("svp-pool-test-");
    const fs::path& base = tmpdir.base();
    fs::path dir;
    {
        ProcessPool pool(1);
        pool.start(0, [](int) {
            // what `run` does for the built-in raw scene's calibration file, then a stop arrives mid-way
            const svp::TempFile t("svp_calib_");
            std::ofstream(t.path()) << "written by the child\n";
            for (;;) ::pause();
            return 0;
        });
        dir = pool.tmp_dir();
        EXPECT_EQ(fs::path(dir).parent_path(), base) << "the children's folder is in the caller's TMPDIR";
        // until the child has made its file (no time cap: CTest's timeout bounds a hang)
        // (or a file beside it: a child that did not get the pool's TMPDIR)
        auto entries = [](const fs::path& d) { return std::distance(fs::directory_iterator(d), fs::directory_iterator()); };
        while (empty_dir(dir) && entries(base) == 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        ASSERT_FALSE(empty_dir(dir)) << "the child's file is not in the pool's folder";
        const auto f = *fs::directory_iterator(dir);
        EXPECT_EQ(f.path().filename().string().rfind("svp_calib_", 0), 0u) << f.path();
    }  // destroyed: the child is SIGKILLed (its TempFile never unwinds) and reaped
    EXPECT_FALSE(fs::exists(dir)) << dir << " was left behind";
    EXPECT_TRUE(empty_dir(base)) << "nothing else in the caller's TMPDIR";
}

TEST(ProcessPool, ChildSeesThePoolsTmpdirAndAnEndedPoolLeavesNothing) {
    const ScopedTmpdir tmpdir("svp-pool-test2-");
    const fs::path& base = tmpdir.base();
    std::string seen, dir;
    {
        ProcessPool pool(2);
        pool.start(7, [](int out_fd) {
            const char* t = std::getenv("TMPDIR");
            return ProcessPool::write_output(out_fd, t ? t : "") ? 0 : 3;
        });
        dir = pool.tmp_dir();
        const auto r = pool.wait_one();
        ASSERT_TRUE(r);
        EXPECT_TRUE(r->exited_ok()) << r->failure();
        EXPECT_EQ(r->tag, 7u);
        seen = r->output;
    }
    EXPECT_EQ(seen, dir);
    EXPECT_TRUE(empty_dir(base));
    ::setenv("TMPDIR", (base / "no-such-folder").c_str(), 1);
    {
        ProcessPool pool(1);
        EXPECT_THROW(pool.start(0, [](int) { return 0; }), svp::Error) << "an unusable TMPDIR is an error, not /tmp";
        EXPECT_EQ(pool.running(), 0u);
    }
}
