#pragma once
// A temporary file (mkstemp in $TMPDIR) removed however the scope ends: error,
// stop signal, return. Used for the built-in scene's calibration file by `run`
// and by the sweep's warm-up of the built-in inputs.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include "svp/golden/error.h"

namespace svp {

class TempFile {
  public:
    explicit TempFile(const std::string& stem) {
        namespace fs = std::filesystem;
        std::string t = (fs::temp_directory_path() / (stem + "XXXXXX")).string();
        const int fd = ::mkstemp(t.data());
        if (fd < 0) throw Error("cannot create a temporary file in " + fs::temp_directory_path().string());
        ::close(fd);
        path_ = t;
    }
    ~TempFile() {
        std::error_code ec;
        std::filesystem::remove(path_, ec);
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

}  // namespace svp
