#include "elab/profile.h"

#include <filesystem>
#include <yaml-cpp/yaml.h>
#include "elab/platform_config.h"
#include "svp/golden/error.h"
#include "util/install_paths.h"

namespace svp {

std::string profile_path(const std::string& name) {
    if (name.find('/') != std::string::npos || name.find(".yml") != std::string::npos ||
        name.find(".yaml") != std::string::npos)
        return name;
    return platform_data_dir() + "/profiles/" + name + ".yml";
}

namespace {
void flatten(const YAML::Node& n, const std::string& prefix, const std::string& file, std::vector<std::string>& out) {
    if (n.IsMap()) {
        for (const auto& kv : n) {
            const std::string k = kv.first.as<std::string>();
            flatten(kv.second, prefix.empty() ? k : prefix + "." + k, file, out);
        }
    } else if (n.IsScalar()) {
        out.push_back(prefix + "=" + n.as<std::string>());
    } else if (!n.IsNull()) {
        throw Error(file + ": key '" + prefix + "' must be a single value");
    }
}
}  // namespace

std::vector<std::string> profile_sets(const std::string& name) {
    const std::string path = profile_path(name);
    if (!std::filesystem::is_regular_file(path))
        throw Error("--profile " + name + ": no such profile (" + path + ")");
    YAML::Node root;
    try {
        root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
        throw Error(path + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + ")");
    }
    std::vector<std::string> sets;
    flatten(root, "", path, sets);
    PlatformConfig check = PlatformConfig::defaults();
    for (const std::string& kv : sets) {
        const auto eq = kv.find('=');
        check.set(kv.substr(0, eq), kv.substr(eq + 1), path);  // unknown key / bad value: one line naming both
    }
    return sets;
}

}  // namespace svp
