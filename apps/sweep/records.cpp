// sweep.jsonl: the records, read back with every field checked (resume, merge), and the file I/O.
#include "apps/sweep/internal.h"

namespace svp::sweep_impl {

[[noreturn]] void io_error(const fs::path& p, const std::string& what, int err) {
    throw Error(p.string() + ": " + what + " (" + std::strerror(err) + ")");
}

void write_all(int fd, const std::string& data, const fs::path& p) {
    size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) io_error(p, "write failed", n < 0 ? errno : ENOSPC);
        done += size_t(n);
    }
}




std::string read_fd(int fd, size_t max, off_t from) {
    std::string s;
    char buf[65536];
    off_t off = from;
    for (;;) {
        const ssize_t n = ::pread(fd, buf, sizeof buf, off);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        s.append(buf, size_t(n));
        off += n;
        if (s.size() > max) break;
    }
    return s;
}

// ---------------------------------------------------------------- reading records
//
// Every file a sweep reads back (its own sweep.jsonl on resume, the shards'
// on --merge, a sweep.json of the earlier format) is untrusted: lines are
// bounded, nesting is counted before the JSON parser sees the text (the
// parser's values are recursive), every field is checked, and any problem is
// one line naming the file and the line.

// Throws when `s` nests arrays/objects deeper than kMaxDepth.
void check_depth(const std::string& s, const std::string& where) {
    int depth = 0;
    bool str = false, esc = false;
    for (char c : s) {
        if (str) {
            if (esc) esc = false;
            else if (c == '\\') esc = true;
            else if (c == '"') str = false;
        } else if (c == '"') {
            str = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxDepth) throw Error(where + ": nested more than " + std::to_string(kMaxDepth) + " deep");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

json parse_json(const std::string& s, const std::string& where) {
    check_depth(s, where);
    try {
        return json::parse(s);
    } catch (const json::exception&) {
        throw Error(where + ": not valid JSON");
    }
}

// A line-by-line reader with a bound on the line length and on the lines.
class LineReader {
  public:
    explicit LineReader(const fs::path& p) : path_(p) {
        fd_ = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd_ < 0) io_error(p, "cannot read", errno);
        struct stat st {};
        if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(fd_);
            throw Error(p.string() + ": not a regular file");
        }
    }
    ~LineReader() { ::close(fd_); }
    // The next line without its '\n'; `complete` is false for a last line without one.
    bool next(std::string& line, bool& complete) {
        line.clear();
        for (;;) {
            const size_t nl = buf_.find('\n', pos_);
            if (nl != std::string::npos) {
                line.append(buf_, pos_, nl - pos_);
                pos_ = nl + 1;
                offset_ += line.size() + 1;
                complete = true;
                return count();
            }
            line.append(buf_, pos_, std::string::npos);
            buf_.clear();
            pos_ = 0;
            if (line.size() > kMaxLine)
                throw Error(where() + ": longer than " + std::to_string(kMaxLine >> 20) + " MB");
            char b[1 << 16];
            ssize_t n;
            while ((n = ::read(fd_, b, sizeof b)) < 0 && errno == EINTR) {
            }
            if (n < 0) io_error(path_, "cannot read", errno);
            if (n == 0) {
                if (line.empty()) return false;
                offset_ += line.size();
                complete = false;
                return count();
            }
            buf_.assign(b, size_t(n));
        }
    }
    std::string where() const { return path_.string() + ": line " + std::to_string(line_ + 1); }
    size_t line_number() const { return line_; }
    uint64_t offset() const { return offset_; }  // just after the line returned

  private:
    bool count() {
        if (++line_ > kMaxLines) throw Error(path_.string() + ": more than " + std::to_string(kMaxLines) + " lines");
        return true;
    }
    fs::path path_;
    int fd_ = -1;
    std::string buf_;
    size_t pos_ = 0, line_ = 0;
    uint64_t offset_ = 0;
};

const json& field(const json& j, const char* k, const std::string& where) {
    if (!j.contains(k)) throw Error(where + ": no '" + k + "'");
    return j.at(k);
}
const std::string& text_field(const json& j, const char* k, const std::string& where) {
    const json& v = field(j, k, where);
    if (!v.is_string()) throw Error(where + ": '" + k + "' must be text");
    return v.get_ref<const std::string&>();
}
bool bool_field(const json& j, const char* k, const std::string& where) {
    const json& v = field(j, k, where);
    if (!v.is_boolean()) throw Error(where + ": '" + k + "' must be true or false");
    return v.get<bool>();
}
double number_field(const json& j, const char* k, const std::string& where) {
    const json& v = field(j, k, where);
    if (!v.is_number() || v.get<double>() < 0) throw Error(where + ": '" + k + "' must be a number >= 0");
    return v.get<double>();
}
// A whole number in [0, limit).
size_t whole_field(const json& j, const char* k, size_t limit, const std::string& where) {
    const json& v = field(j, k, where);
    if (!(v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0)) || v.get<uint64_t>() >= limit)
        throw Error(where + ": '" + k + "' must be a whole number of 0.." + std::to_string(limit - 1) + ", not " +
                    v.dump().substr(0, 40));
    return size_t(v.get<uint64_t>());
}
void only_keys(const json& j, std::initializer_list<const char*> keys, const std::string& where) {
    for (const auto& [k, v] : j.items())
        if (std::none_of(keys.begin(), keys.end(), [&k = k](const char* a) { return k == a; }))
            throw Error(where + ": unknown field '" + k.substr(0, 60) + "'");
}

// The sweep definition (--platform, --set, --frames, --grid, points): throws naming what is wrong.
void validate_definition(const json& d, const std::string& where) {
    const std::string w = where + ": sweep definition";
    if (!d.is_object()) throw Error(w + " is not an object");
    only_keys(d, {"platform", "sets", "frames", "grid", "points", "quality", "quality_gt_scale"}, w);
    text_field(d, "platform", w);
    if (d.contains("quality")) text_field(d, "quality", w);
    if (d.contains("quality_gt_scale")) number_field(d, "quality_gt_scale", w);
    const json& sets = field(d, "sets", w);
    if (!sets.is_array() || !std::all_of(sets.begin(), sets.end(), [](const json& s) { return s.is_string(); }))
        throw Error(w + ": 'sets' must be a list of KEY=VALUE texts");
    whole_field(d, "frames", 100001, w);
    const json& grid = field(d, "grid", w);
    if (!grid.is_array() || grid.empty()) throw Error(w + ": 'grid' must be a non-empty list of {key, values}");
    const PlatformConfig defaults = PlatformConfig::defaults();
    std::set<std::string> keys;
    size_t total = 1;
    for (const json& g : grid) {
        if (!g.is_object()) throw Error(w + ": 'grid' must be a non-empty list of {key, values}");
        only_keys(g, {"key", "values"}, w + ": grid");
        const std::string& key = text_field(g, "key", w + ": grid");
        if (!find_key(key)) throw Error(w + ": grid: unknown key '" + key.substr(0, 60) + "'");
        if (!keys.insert(key).second) throw Error(w + ": grid: key '" + key + "' is given twice");
        const json& vs = field(g, "values", w + ": grid " + key);
        if (!vs.is_array() || vs.empty()) throw Error(w + ": grid " + key + ": 'values' must be a non-empty list");
        std::set<std::string> seen;
        for (const json& v : vs) {
            if (!v.is_string() || v.get_ref<const std::string&>().empty())
                throw Error(w + ": grid " + key + ": values must be non-empty texts");
            if (!seen.insert(v.get<std::string>()).second)
                throw Error(w + ": grid " + key + ": value '" + v.get<std::string>() + "' is given twice");
            PlatformConfig c = defaults;
            c.set(key, v.get<std::string>(), w + ": grid");  // in the key's range
        }
        total *= vs.size();
        if (total > kMaxPoints) throw Error(w + ": more than 100000 points");
    }
    const size_t points = whole_field(d, "points", kMaxPoints + 1, w);
    if (points != total)
        throw Error(w + ": 'points' is " + std::to_string(points) + " but the grid has " + std::to_string(total));
}

// One point record, every field checked against the sweep it belongs to.
// Returns its status (a record of the earlier sweep.json has none: ok if simulated).
std::string validate_record(const json& r, const std::vector<Axis>& axes, size_t points, const std::string& where) {
    if (!r.is_object()) throw Error(where + ": a record must be an object");
    only_keys(r, {"index", "point", "status", "values", "feasible", "reason", "simulated", "device", "bram36_capacity",
                  "wall_s", "config", "report", "limited_by"},
              where);
    const size_t index = whole_field(r, "index", points, where);
    const json& pt = field(r, "point", where);
    if (!pt.is_object()) throw Error(where + ": 'point' must be an object of the swept keys");
    const std::vector<std::string> expect = values_at(axes, index);
    for (const Axis& a : axes)
        if (!pt.contains(a.key)) throw Error(where + ": 'point' has no " + a.key);
    for (const auto& [k, v] : pt.items()) {
        const auto a = std::find_if(axes.begin(), axes.end(), [&k = k](const Axis& x) { return x.key == k; });
        if (a == axes.end()) throw Error(where + ": 'point' has '" + k.substr(0, 60) + "', which is not swept");
        const std::string& e = expect[size_t(a - axes.begin())];
        if (!v.is_string() || v.get_ref<const std::string&>() != e)
            throw Error(where + ": point " + std::to_string(index + 1) + " has " + k + " = " + v.dump().substr(0, 40) +
                        ", the grid says " + e);
    }
    const json& values = field(r, "values", where);
    if (!values.is_object()) throw Error(where + ": 'values' must be an object");
    for (const auto& [k, v] : values.items()) {
        if (!known_value_column(k)) throw Error(where + ": 'values' has an unknown column '" + k.substr(0, 60) + "'");
        if (!v.is_null() && !v.is_number()) throw Error(where + ": value " + k + " must be a number or null");
    }
    bool_field(r, "feasible", where);
    text_field(r, "reason", where);
    if (r.contains("limited_by")) text_field(r, "limited_by", where);
    const bool simulated = bool_field(r, "simulated", where);
    text_field(r, "device", where);
    number_field(r, "bram36_capacity", where);
    number_field(r, "wall_s", where);
    const json& cfg = field(r, "config", where);
    if (!cfg.is_object()) throw Error(where + ": 'config' must be an object");
    for (const auto& [k, v] : cfg.items()) {
        if (!find_key(k)) throw Error(where + ": 'config' has an unknown key '" + k.substr(0, 60) + "'");
        if (!v.is_string()) throw Error(where + ": config " + k + " must be text");
    }
    if (r.contains("report") && !r.at("report").is_object()) throw Error(where + ": 'report' must be an object");
    if (!r.contains("status")) return simulated ? "ok" : "failed";
    const std::string& st = text_field(r, "status", where);
    if (st != "ok" && st != "failed" && st != "crashed")
        throw Error(where + ": 'status' must be ok, failed or crashed, not '" + st.substr(0, 40) + "'");
    if ((st == "ok") != simulated) throw Error(where + ": 'status' " + st + " disagrees with 'simulated'");
    return st;
}



json header_line(const json& def, const std::string& shard) {
    return {{"stereo_vp_sweep_records", 1}, {"sweep", def}, {"shard", shard}};
}

void read_header(const json& h, RecordFile& f, const std::string& where) {
    if (!h.is_object() || !h.contains("stereo_vp_sweep_records")) throw Error(where + ": not a stereo-vp sweep record file");
    only_keys(h, {"stereo_vp_sweep_records", "sweep", "shard"}, where);
    if (h.at("stereo_vp_sweep_records") != 1) throw Error(where + ": unknown record format version");
    validate_definition(field(h, "sweep", where), where);
    f.def = h.at("sweep");
    f.shard = text_field(h, "shard", where);
}

void add_record(RecordFile& f, const std::vector<Axis>& axes, json r, const std::string& where, uint64_t off, uint64_t len) {
    const std::string status = validate_record(r, axes, f.def.at("points").get<size_t>(), where);
    Record rec;
    rec.index = r.at("index").get<size_t>();
    rec.status = status;
    rec.config = r.at("config").dump();
    rec.offset = off;
    rec.length = len;
    r["status"] = status;
    rec.lean = lean(r);
    if (f.legacy) rec.line = r.dump() + "\n";
    f.records[rec.index] = std::move(rec);
}

// DIR/sweep.jsonl, or else DIR/sweep.json of the earlier format; `must` = a missing one is an error.
bool read_records(const fs::path& dir, RecordFile& f, bool must) {
    f.path = dir / kRecords;
    if (fs::exists(f.path)) {
        LineReader in(f.path);
        std::string line;
        bool complete = false;
        if (!in.next(line, complete) || !complete) throw Error(f.path.string() + ": empty or incomplete (no header line)");
        read_header(parse_json(line, in.where()), f, f.path.string() + ": line 1");
        const std::vector<Axis> axes = axes_of(f.def);
        f.valid_bytes = in.offset();
        while (true) {
            const uint64_t start = in.offset();
            if (!in.next(line, complete)) break;
            if (!complete) break;  // a last line torn by a crash or a full disk: not a record
            const std::string where = f.path.string() + ": line " + std::to_string(in.line_number());
            add_record(f, axes, parse_json(line, where), where, start, line.size() + 1);
            f.valid_bytes = in.offset();
        }
        return true;
    }
    const fs::path old = dir / "sweep.json";
    if (!fs::exists(old)) {
        if (must) throw Error(dir.string() + ": no " + kRecords + " (not a sweep output folder)");
        return false;
    }
    // the earlier format: one JSON document {sweep, shard, columns, rows}, rewritten after every point
    f.path = old;
    f.legacy = true;
    std::string text;
    {
        const int fd = ::open(old.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) io_error(old, "cannot read", errno);
        struct stat st {};
        if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(fd);
            throw Error(old.string() + ": not a regular file");
        }
        if (uint64_t(st.st_size) > 4 * uint64_t(kMaxLine)) {
            ::close(fd);
            throw Error(old.string() + ": larger than " + std::to_string(4 * (kMaxLine >> 20)) + " MB");
        }
        text = read_fd(fd, 4 * kMaxLine);
        ::close(fd);
    }
    const json j = parse_json(text, old.string());
    if (!j.is_object() || !j.contains("sweep") || !j.contains("rows") || !j.at("rows").is_array())
        throw Error(old.string() + ": not a stereo-vp sweep");
    if (j.contains("records")) {  // a summary of this format: the records are in sweep.jsonl
        throw Error(old.string() + ": a summary; its records (" + std::string(kRecords) + ") are missing");
    }
    validate_definition(j.at("sweep"), old.string());
    f.def = j.at("sweep");
    f.shard = j.contains("shard") && j.at("shard").is_string() ? j.at("shard").get<std::string>() : "";
    const std::vector<Axis> axes = axes_of(f.def);
    size_t n = 0;
    for (const json& r : j.at("rows")) {
        const std::string where = old.string() + ": row " + std::to_string(++n);
        add_record(f, axes, r, where, 0, 0);
    }
    return true;
}

// The line of `rec` as it is in the file (sweep.jsonl), or made from a legacy sweep.json's row.
std::string record_line(const RecordFile& f, const Record& rec) {
    if (f.legacy) return rec.line;
    const int fd = ::open(f.path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) io_error(f.path, "cannot read", errno);
    std::string s(rec.length, '\0');
    size_t done = 0;
    while (done < s.size()) {
        const ssize_t n = ::pread(fd, s.data() + done, s.size() - done, off_t(rec.offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            ::close(fd);
            throw Error(f.path.string() + ": changed while it was read");
        }
        done += size_t(n);
    }
    ::close(fd);
    return s;
}

}  // namespace svp::sweep_impl
