#include "svp/golden/input_limits.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include "svp/golden/error.h"

namespace svp {

std::string one_line(const std::string& s) {
    size_t bad = 0;
    for (unsigned char c : s) bad += (c < 0x20 || c == 0x7f);
    if (bad == 0) return s;
    std::string o;
    o.reserve(s.size() + 3 * bad);
    for (unsigned char c : s) {
        if (c == '\n') o += "\\n";
        else if (c == '\r') o += "\\r";
        else if (c == '\t') o += "\\t";
        else if (c < 0x20 || c == 0x7f) {
            char b[8];
            std::snprintf(b, sizeof b, "\\x%02X", c);
            o += b;
        } else o += char(c);
    }
    return o;
}

std::string read_text_file(const std::string& path, size_t max_bytes, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw Error(path + ": no such " + what);
    const auto size = fs::file_size(path, ec);
    if (ec) throw Error(path + ": cannot read the " + what);
    if (size > max_bytes)
        throw Error(path + ": " + std::to_string(size) + " bytes is more than the " + std::to_string(max_bytes) +
                    " a " + what + " may have");
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(path + ": cannot read the " + what);
    std::string s;
    s.resize(size_t(size));
    f.read(s.data(), std::streamsize(size));
    if (size_t(f.gcount()) != size) throw Error(path + ": cannot read the " + what);
    return s;
}

void check_nesting(const std::string& text, const std::string& path, int max_depth) {
    int flow = 0, line = 1;
    bool line_start = true;
    int block = 0;  // nesting opened at the start of this line (indent + indicators)
    char quote = 0;
    auto refuse = [&] {
        throw Error(path + ": nested deeper than " + std::to_string(max_depth) + " levels (line " + std::to_string(line) +
                    ")");
    };
    char prev = '\n';  // the last character outside a quote or comment
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            line_start = true;
            block = 0;
            prev = c;
            continue;  // (a quoted scalar may run over lines)
        }
        if (quote) {
            if (c == '\\' && quote == '"') ++i;
            else if (c == quote) quote = 0, prev = c;
            continue;
        }
        if (line_start) {
            // indentation: at most one level per column, and "- ", "? ", ": " each open one
            if (c == ' ' || c == '\t') {
                if (++block > 4 * max_depth) refuse();
                prev = c;
                continue;
            }
            if ((c == '-' || c == '?' || c == ':') && (i + 1 == text.size() || text[i + 1] == ' ' || text[i + 1] == '\n')) {
                if ((block += 2) > 4 * max_depth) refuse();
                prev = ' ';
                ++i;
                continue;
            }
            line_start = false;
        }
        const bool after_space = prev == ' ' || prev == '\t' || prev == '\n';
        const bool scalar_start = after_space || prev == ':' || prev == '[' || prev == '{' || prev == ',' || prev == '-';
        if (c == '#' && after_space) {  // a comment runs to the end of the line (YAML: after white space)
            while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
            continue;
        }
        if ((c == '"' || c == '\'') && scalar_start) {
            quote = c;  // a quoted scalar starts only where a scalar can start
            continue;
        }
        if (c == '[' || c == '{') {
            if (++flow > max_depth) refuse();
        } else if ((c == ']' || c == '}') && flow > 0) {
            --flow;
        }
        prev = c;
    }
}

}  // namespace svp
