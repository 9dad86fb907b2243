#pragma once
// The platform description: a YAML file (platform/zedboard.yml) flattened
// into dotted keys, every key known to a registry with its type and range,
// `--set KEY=VALUE` overrides on top. Unknown keys and bad values are
// refused before anything is built.
#include <cstdint>
#include <map>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>
#include "svp/golden/params.h"

namespace svp {

struct Platform;

// Every key: the union of the blocks' parameter tables (platform_params.h);
// interconnects.<name>.* is a family (one entry each, `<name>` in the key).
const std::vector<KeySpec>& key_registry();
const KeySpec* find_key(const std::string& key);
// Levenshtein distance ("did you mean" for keys here, for subcommands in apps/main.cpp)
size_t edit_distance(const std::string& a, const std::string& b);
// " (did you mean 'sgm.blocks'?)" for a mistyped key: the registry's closest
// key within 2 edits (or 3 for a long one); "" when none is that close.
std::string did_you_mean_key(const std::string& key);

class PlatformConfig {
  public:
    // Defaults of every key, then the file (if any), then the overrides.
    static PlatformConfig load(const std::string& path, const std::vector<std::string>& sets);
    static PlatformConfig defaults();
    // The typed parameters of every block (what the SoC is built from).
    // elaborate() makes the one Platform of a run.
    Platform platform() const;
    // Platforms made in this process so far (issue 22 item 3: a run makes one).
    static uint64_t platforms_made();

    void set(const std::string& key, const std::string& value, const std::string& origin);
    const std::string& text(const std::string& key) const;
    double real(const std::string& key) const;
    int64_t integer(const std::string& key) const;
    bool flag(const std::string& key) const;
    const std::map<std::string, std::string>& values() const { return values_; }
    const std::string& source() const { return source_; }
    // Keys whose value came from a default rather than the file or --set.
    std::vector<std::string> defaulted() const;

  private:
    std::map<std::string, std::string> values_;
    std::map<std::string, std::string> origin_;
    std::string source_ = "built-in defaults";
};

// The golden-model parameters of a platform (image size, sgm.*).
struct SgmConfig;
SgmConfig sgm_config_of(const PlatformConfig& cfg);

// A YAML file the tool reads (platform, scenario, timing reference): size and
// nesting checked before parsing, one document, no key twice in a map, aliases
// bounded. Throws svp::Error "<path>: ..." in one line.
YAML::Node load_yaml_file(const std::string& path, const std::string& what);

// Parses "0x43C00000", "1024", "1.5e3"; throws svp::Error naming `what`.
double parse_number(const std::string& text, const std::string& what);

}  // namespace svp
