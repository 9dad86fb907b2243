#include "apps/report/html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include "apps/plot_style.h"
#include "svp/golden/error.h"

namespace svp::page {

std::string esc(const std::string& s) {
    std::string o;
    o.reserve(s.size() + s.size() / 8);
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            case '\'': o += "&#39;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string base64(const std::string& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string o;
    o.reserve((in.size() + 2) / 3 * 4);
    size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
        o += t[v >> 18 & 63], o += t[v >> 12 & 63], o += t[v >> 6 & 63], o += t[v & 63];
    }
    if (i + 1 == in.size()) {
        const unsigned v = (unsigned char)in[i] << 16;
        o += t[v >> 18 & 63], o += t[v >> 12 & 63], o += "==";
    } else if (i + 2 == in.size()) {
        const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
        o += t[v >> 18 & 63], o += t[v >> 12 & 63], o += t[v >> 6 & 63], o += '=';
    }
    return o;
}

std::string fmt(double v, int digits) {
    if (!std::isfinite(v)) return "";
    char b[64];
    if (v == std::floor(v) && std::fabs(v) < 1e15) std::snprintf(b, sizeof b, "%.0f", v);
    else if (std::fabs(v) >= std::pow(10.0, digits)) std::snprintf(b, sizeof b, "%.0f", v);
    else if (std::fabs(v) < 1e-3) std::snprintf(b, sizeof b, "%.*g", digits, v);
    else {
        // `digits` significant digits in fixed notation
        const int mag = int(std::floor(std::log10(std::fabs(v))));
        std::snprintf(b, sizeof b, "%.*f", std::max(0, digits - 1 - mag), v);
        std::string t = b;  // no trailing zeros: 131.5, not 131.500
        if (t.find('.') != std::string::npos) {
            t.erase(t.find_last_not_of('0') + 1);
            if (t.back() == '.') t.pop_back();
        }
        return t;
    }
    return b;
}

// ---------------------------------------------------------------- SVG

namespace {

const char* kSvgNs = "http://www.w3.org/2000/svg";
const char* kXlinkNs = "http://www.w3.org/1999/xlink";
const char* kXmlNs = "http://www.w3.org/XML/1998/namespace";

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower((unsigned char)c));
    return s;
}

// url(#id) -> url(#<prefix>id); false when a url() points anywhere else
bool rewrite_urls(std::string& v, const std::string& prefix) {
    std::string out;
    size_t pos = 0;
    const std::string lv = lower(v);
    for (;;) {
        const size_t u = lv.find("url(", pos);
        if (u == std::string::npos) break;
        size_t q = u + 4;
        while (q < v.size() && (v[q] == ' ' || v[q] == '\'' || v[q] == '"')) ++q;
        if (q >= v.size() || v[q] != '#') return false;
        out += v.substr(pos, q + 1 - pos) + prefix;
        pos = q + 1;
    }
    out += v.substr(pos);
    v = out;
    return true;
}

struct SvgWriter {
    std::string prefix, out;

    void element(xmlNodePtr n, bool root) {
        if (!n->ns || std::string((const char*)n->ns->href) != kSvgNs) return;  // not SVG: dropped with its content
        const std::string name = (const char*)n->name;
        const std::string ln = lower(name);
        if (ln == "script" || ln == "style" || ln == "foreignobject" || ln == "iframe") return;
        out += "<" + name;
        if (root) out += " class=\"inlined\"";
        for (xmlAttrPtr a = n->properties; a; a = a->next) {
            const std::string an = (const char*)a->name;
            const std::string ans = a->ns ? (const char*)a->ns->href : "";
            std::string qn = an;
            if (!ans.empty()) {
                if (ans == kXlinkNs) qn = "xlink:" + an;
                else if (ans == kXmlNs) qn = "xml:" + an;
                else continue;  // attributes of other vocabularies (inkscape:, sodipodi:)
            }
            if (lower(an).rfind("on", 0) == 0) continue;  // event handlers
            xmlChar* raw = xmlNodeListGetString(n->doc, a->children, 1);
            std::string v = raw ? (const char*)raw : "";
            xmlFree(raw);
            if (an == "href") {
                if (v.empty() || v[0] != '#') continue;  // no link out of the document
                v = "#" + prefix + v.substr(1);
            } else if (an == "id" && ans.empty()) {
                v = prefix + v;
            } else if (lower(v).find("url(") != std::string::npos) {
                if (!rewrite_urls(v, prefix)) continue;
            }
            if (lower(v).find("javascript:") != std::string::npos) continue;
            out += " " + qn + "=\"" + esc(v) + "\"";
        }
        out += ">";
        for (xmlNodePtr c = n->children; c; c = c->next) {
            if (c->type == XML_ELEMENT_NODE) element(c, false);
            else if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) {
                if (c->content) out += esc((const char*)c->content);
            }
        }
        out += "</" + name + ">";
    }
};

}  // namespace

std::string inline_svg(const std::string& text, const std::string& prefix, std::string& why) {
    // entities could expand a small file into gigabytes: refused, like a .hwh's
    if (text.find("<!ENTITY") != std::string::npos) {
        why = "has an ENTITY declaration";
        return "";
    }
    static const bool init = (xmlInitParser(), true);
    (void)init;
    xmlResetLastError();
    std::unique_ptr<xmlDoc, void (*)(xmlDocPtr)> doc(
        xmlReadMemory(text.data(), int(text.size()), "plot.svg", nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
        xmlFreeDoc);
    if (!doc) {
        const xmlError* e = xmlGetLastError();
        std::string m = e && e->message ? e->message : "";
        m.erase(m.find_last_not_of(" \t\r\n") + 1);
        why = "not valid XML" + std::string(m.empty() ? "" : " (" + one_line(m) + ")");
        return "";
    }
    xmlNodePtr root = xmlDocGetRootElement(doc.get());
    if (!root || !root->ns || std::string((const char*)root->ns->href) != kSvgNs || std::string((const char*)root->name) != "svg") {
        why = "its root element is not an SVG <svg>";
        return "";
    }
    SvgWriter w;
    w.prefix = prefix;
    w.element(root, true);
    return w.out;
}

// ---------------------------------------------------------------- charts

size_t pareto_front(std::vector<ChartPoint>& pts) {
    size_t n = 0;
    for (auto& p : pts) {
        p.front = false;
        if (!p.feasible || !std::isfinite(p.x) || !std::isfinite(p.y)) continue;
        bool dominated = false;
        for (const auto& q : pts) {
            if (&q == &p || !q.feasible || !std::isfinite(q.x) || !std::isfinite(q.y)) continue;
            if (q.x <= p.x && q.y >= p.y && (q.x < p.x || q.y > p.y)) {
                dominated = true;
                break;
            }
        }
        p.front = !dominated;
        n += p.front;
    }
    return n;
}

namespace {

// Tick positions 1/2/5 x 10^k covering [lo, hi], about n of them.
std::vector<double> ticks(double lo, double hi, int n) {
    std::vector<double> t;
    if (!(hi > lo)) return {lo};
    const double raw = (hi - lo) / std::max(1, n);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) t.push_back(std::fabs(v) < step * 1e-9 ? 0 : v);
    return t;
}

// The range of `v` padded by 6 % (a single value: +-1 or +-10 %). Values that are all >= 0
// (every chart's: fps, W, BRAM, %: quantities that cannot be negative) get a range from 0, as
// the gnuplot plots do.
void range_of(const std::vector<double>& v, double& lo, double& hi) {
    lo = INFINITY, hi = -INFINITY;
    for (double x : v)
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    const bool from0 = lo >= 0;
    if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
        const double d = lo != 0 ? std::fabs(lo) * 0.1 : 1;
        lo -= d, hi += d;
    }
    if (from0) lo = 0;
    const double pad = (hi - lo) * 0.06;
    if (!from0) lo -= pad;
    hi += pad;
}

std::string n2(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
}

struct Frame {
    int w = 620, h = 420, l = 72, r = 18, t = 50, b = 52;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    bool int_y = false;  // counts: integer ticks only
    double px(double x) const { return l + (x - x0) / (x1 - x0) * (w - l - r); }
    double py(double y) const { return h - b - (y - y0) / (y1 - y0) * (h - t - b); }
    // axes, grid, tick labels, axis titles and the chart title
    std::string draw(const std::string& title, const std::string& xlabel, const std::string& ylabel, const std::string& legend) const {
        std::string s = "<svg class=\"chart\" width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) + "\" viewBox=\"0 0 " +
                        std::to_string(w) + " " + std::to_string(h) + "\" role=\"img\">";
        s += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) + "\" fill=\"#fff\"/>";
        s += "<text x=\"" + std::to_string(l) + "\" y=\"20\" class=\"ct\">" + esc(title) + "</text>";
        s += legend;
        for (double x : ticks(x0, x1, 6)) {
            s += "<line x1=\"" + n2(px(x)) + "\" x2=\"" + n2(px(x)) + "\" y1=\"" + std::to_string(t) + "\" y2=\"" + std::to_string(h - b) +
                 "\" class=\"grid\"/>";
            s += "<text x=\"" + n2(px(x)) + "\" y=\"" + std::to_string(h - b + 16) + "\" class=\"tk\" text-anchor=\"middle\">" +
                 esc(fmt(x, 4)) + "</text>";
        }
        for (double y : ticks(y0, y1, 5)) {
            if (int_y && y != std::floor(y)) continue;
            s += "<line x1=\"" + std::to_string(l) + "\" x2=\"" + std::to_string(w - r) + "\" y1=\"" + n2(py(y)) + "\" y2=\"" + n2(py(y)) +
                 "\" class=\"grid\"/>";
            s += "<text x=\"" + std::to_string(l - 6) + "\" y=\"" + n2(py(y) + 4) + "\" class=\"tk\" text-anchor=\"end\">" +
                 esc(fmt(y, 4)) + "</text>";
        }
        s += "<rect x=\"" + std::to_string(l) + "\" y=\"" + std::to_string(t) + "\" width=\"" + std::to_string(w - l - r) +
             "\" height=\"" + std::to_string(h - t - b) + "\" class=\"box\"/>";
        s += "<text x=\"" + std::to_string((l + w - r) / 2) + "\" y=\"" + std::to_string(h - 12) + "\" class=\"al\" text-anchor=\"middle\">" +
             esc(xlabel) + "</text>";
        s += "<text transform=\"translate(16," + std::to_string((t + h - b) / 2) + ") rotate(-90)\" class=\"al\" text-anchor=\"middle\">" +
             esc(ylabel) + "</text>";
        return s;
    }
};

}  // namespace

std::string scatter_svg(const std::vector<ChartPoint>& pts, const std::string& title, const std::string& xlabel,
                        const std::string& ylabel, int width, int height) {
    Frame f;
    f.w = width, f.h = height;
    std::vector<double> xs, ys;
    for (const auto& p : pts)
        if (std::isfinite(p.x) && std::isfinite(p.y)) xs.push_back(p.x), ys.push_back(p.y);
    range_of(xs, f.x0, f.x1);
    range_of(ys, f.y0, f.y1);
    // the Pareto style of every plot (apps/plot_style.h): dominated points small blue dots, the
    // front large green dots on a dashed green staircase, red crosses for what does not fit;
    // inline styles, so the page's stylesheet cannot make them differ from the gnuplot plots'
    // (colours only: the outline and its hover highlight stay the stylesheet's)
    const std::string dom_style = std::string("fill:") + plot::kDominatedColour, front_style = std::string("fill:") + plot::kFrontColour,
                      bad_style = std::string("stroke:") + plot::kInfeasibleColour,
                      stair_style = std::string("fill:none;stroke:") + plot::kFrontColour + ";stroke-width:2;stroke-dasharray:6 4";
    // the legend above the graph, under the title (never over the data or an axis label)
    const std::string legend =
        "<g class=\"legend\" transform=\"translate(" + std::to_string(f.l + 6) + ",38)\">"
        "<circle cx=\"0\" cy=\"0\" r=\"4.5\" class=\"p-ok\" style=\"" + dom_style + "\"/><text x=\"9\" y=\"4\">" + esc(plot::kDominatedTitle) +
        "</text><path d=\"M140,0 h16\" style=\"" + stair_style + "\"/><circle cx=\"148\" cy=\"0\" r=\"7\" class=\"p-front\" style=\"" +
        front_style + "\"/><text x=\"162\" y=\"4\">" + esc(plot::kFrontTitle) + "</text><path d=\"M250,-5 l10,10 m0,-10 l-10,10\" class=\"p-bad\" style=\"" +
        bad_style + "\"/><text x=\"266\" y=\"4\">" + esc(plot::kInfeasibleTitle) + "</text></g>";
    std::string s = f.draw(title, xlabel, ylabel, legend);
    // the front as a staircase through the corners its neighbours both dominate (min x, max y)
    std::vector<std::pair<double, double>> fr;
    for (const auto& p : pts)
        if (p.front) fr.push_back({p.x, p.y});
    const auto stair = plot::staircase(fr, false, true);
    if (stair.size() >= 2) {
        std::string d;
        for (size_t i = 0; i < stair.size(); ++i) d += (i ? " L" : "M") + n2(f.px(stair[i].first)) + "," + n2(f.py(stair[i].second));
        s += "<path d=\"" + d + "\" class=\"front-line\" style=\"" + stair_style + "\"/>";
    }
    // infeasible first, then feasible, the front on top
    for (int pass = 0; pass < 3; ++pass)
        for (const auto& p : pts) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
            const int kind = !p.feasible ? 0 : p.front ? 2 : 1;
            if (kind != pass) continue;
            const std::string cx = n2(f.px(p.x)), cy = n2(f.py(p.y)), tip = "<title>" + esc(p.tip) + "</title>";
            if (kind == 0)
                s += "<path d=\"M" + n2(f.px(p.x) - 5) + "," + n2(f.py(p.y) - 5) + " l10,10 m0,-10 l-10,10\" class=\"p-bad pt\" style=\"" + bad_style +
                     "\">" + tip + "</path>";
            else
                s += "<circle cx=\"" + cx + "\" cy=\"" + cy + "\" r=\"" + (kind == 2 ? "7" : "4.5") + "\" class=\"" + (kind == 2 ? "p-front" : "p-ok") +
                     " pt\" style=\"" + (kind == 2 ? front_style : dom_style) + "\">" + tip + "</circle>";
        }
    return s + "</svg>";
}

std::string histogram_svg(const std::vector<double>& values, const std::string& title, const std::string& xlabel, int width,
                          int height) {
    std::vector<double> v;
    for (double x : values)
        if (std::isfinite(x)) v.push_back(x);
    if (v.empty()) return "";
    double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
    double mean = 0;
    for (double x : v) mean += x;
    mean /= double(v.size());
    const int nb = std::clamp(int(std::ceil(std::sqrt(double(v.size())))) + 2, 5, 40);
    if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
    const double bw = (hi - lo) / nb;
    std::vector<int> count(size_t(nb), 0);
    for (double x : v) count[size_t(std::min(nb - 1, int((x - lo) / bw)))]++;
    Frame f;
    f.w = width, f.h = height, f.int_y = true;
    f.x0 = lo - bw * 0.5, f.x1 = hi + bw * 0.5;
    f.y0 = 0, f.y1 = *std::max_element(count.begin(), count.end()) * 1.15;
    const std::string legend = "<g class=\"legend\" transform=\"translate(" + std::to_string(width - f.r - 200) +
                               ",38)\"><path d=\"M0,0 h18\" class=\"mean\"/><text x=\"24\" y=\"4\">mean " + esc(fmt(mean, 4)) +
                               " ms, " + std::to_string(v.size()) + " frames</text></g>";
    std::string s = f.draw(title, xlabel, "frames", legend);
    for (int i = 0; i < nb; ++i) {
        if (!count[size_t(i)]) continue;
        const double a = lo + i * bw, b = a + bw;
        const double x = f.px(a) + 1, w = std::max(1.0, f.px(b) - f.px(a) - 2), y = f.py(count[size_t(i)]);
        s += "<rect x=\"" + n2(x) + "\" y=\"" + n2(y) + "\" width=\"" + n2(w) + "\" height=\"" + n2(f.py(0) - y) +
             "\" class=\"hbar pt\"><title>" + esc(fmt(a, 4) + " - " + fmt(b, 4) + " ms: " + std::to_string(count[size_t(i)]) +
                                                   (count[size_t(i)] == 1 ? " frame" : " frames")) +
             "</title></rect>";
    }
    s += "<line x1=\"" + n2(f.px(mean)) + "\" x2=\"" + n2(f.px(mean)) + "\" y1=\"" + std::to_string(f.t) + "\" y2=\"" +
         std::to_string(height - f.b) + "\" class=\"mean\"/>";
    return s + "</svg>";
}

std::string pct_bar(double pct) {
    if (!std::isfinite(pct)) return "";
    const double w = std::clamp(pct, 0.0, 100.0);
    char b[64];
    std::snprintf(b, sizeof b, "%.1f", w);
    return std::string("<div class=\"bar\"><span class=\"") + (pct > 100 ? "over" : pct > 90 ? "high" : "ok") + "\" style=\"width:" + b +
           "%\"></span></div>";
}

}  // namespace svp::page
