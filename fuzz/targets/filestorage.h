#pragma once
// OpenCV FileStorage picks its parser (YAML, XML, JSON) from the file name;
// the command line takes whatever name the user gives, so the harness names
// the scratch file after what the content looks like.
#include <cstddef>
#include <cstdint>
#include <string>

namespace svp::fuzz {
inline std::string filestorage_name(const std::string& stem, const uint8_t* data, size_t size) {
    size_t i = 0;
    while (i < size && (data[i] == ' ' || data[i] == '\t' || data[i] == '\n' || data[i] == '\r')) ++i;
    if (i < size && data[i] == '<') return stem + ".xml";
    if (i < size && data[i] == '{') return stem + ".json";
    return stem + ".yml";
}
}  // namespace svp::fuzz
