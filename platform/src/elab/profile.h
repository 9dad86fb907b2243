#pragma once
// `--profile NAME` on match and run: a named set of platform keys in
// platform/profiles/NAME.yml (or a YAML file given by path), applied before
// any --set so an explicit --set wins.
#include <string>
#include <vector>

namespace svp {

// platform/profiles/NAME.yml for a bare name, else NAME itself (a path).
std::string profile_path(const std::string& name);
// The profile's keys as KEY=VALUE, in file order; every key and value checked
// against the key registry (svp::Error naming the file and the key).
std::vector<std::string> profile_sets(const std::string& name);

}  // namespace svp
