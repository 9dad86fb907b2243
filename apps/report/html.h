#pragma once
// The pieces of `stereo-vp report`'s page: escaping, data: URIs, SVG from a
// folder made safe to inline, and the charts the tool draws itself (inline
// SVG, no script: each point's keys are in its <title>, shown on hover).
#include <string>
#include <vector>
#include "apps/plot_style.h"  // the words, units and Pareto style the charts share with the gnuplot plots

namespace svp::page {

// Text for HTML element content and attribute values (& < > " ').
std::string esc(const std::string& s);
// RFC 4648 base64 (for data: URIs).
std::string base64(const std::string& bytes);
// A number as a person reads it: `digits` significant digits, no exponent
// for ordinary magnitudes; "" for NaN.
std::string fmt(double v, int digits = 4);

// An SVG file's markup made safe to inline in the page: parsed as XML (no
// DTD, no entities, no network), only SVG elements kept (no script, style,
// foreignObject, no element of another namespace), no event attributes, no
// link or url() that leaves the document, every id prefixed with `prefix` so
// that several SVGs in one page do not collide, no namespace declarations
// (the HTML parser puts <svg> in its namespace). Returns "" and sets `why`
// when the file is not usable SVG.
std::string inline_svg(const std::string& text, const std::string& prefix, std::string& why);

// ---------------------------------------------------------------- charts

struct ChartPoint {
    double x = 0, y = 0;
    std::string tip;    // the <title>: the point's keys and values, one per line
    bool feasible = true;
    bool front = false; // set by pareto_front()
};

// Marks the points on the front of (min x, max y) among the feasible points
// with finite coordinates: no other such point has x <= and y >= with one of
// them strict. Returns how many.
size_t pareto_front(std::vector<ChartPoint>& pts);

// A scatter plot of the points with the front drawn as a staircase and
// highlighted; infeasible points as crosses. Inline SVG, width x height px.
std::string scatter_svg(const std::vector<ChartPoint>& pts, const std::string& title, const std::string& xlabel,
                        const std::string& ylabel, int width = 620, int height = 420);

// A histogram of `values` (finite ones), a bar's <title> giving its range and
// count, the mean marked.
std::string histogram_svg(const std::vector<double>& values, const std::string& title, const std::string& xlabel,
                          int width = 620, int height = 300);

// A horizontal bar of `pct` % (clamped at 100 in width; red over 100).
std::string pct_bar(double pct);

}  // namespace svp::page
