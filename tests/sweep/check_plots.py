#!/usr/bin/env python3
"""The rules of issue 24 item 3 ("plots for a slide") that can be read off a gnuplot script.

    check_plots.py [--labels REGEX] [--run] SCRIPT.gp...

For every plot command of the scripts (sweep-plots.gp, explore's front-plots.gp):
  key      the legend is outside the graph: the last `set key` before the plot says
           `outside` (or `at screen X, screen Y` with Y <= 0.05: a figure's shared legend at its
           foot) or the key is unset; never gnuplot's default (inside, over the data)
  yrange   the y range starts at 0 (`[0:*]` or `[0<*:*]`: every quantity plotted is
           non-negative) and the bottom offset is 0 (with one gnuplot puts the axis below 0)
  xrange   a numeric x axis starts at 0 at the lowest (`[0:*]` / `[0<*:*]`, left offset 0 with
           `[0:*]`); a non-numeric one (explicit ordinal tics) is exempt
  series   every titled series drawn with lines has its own point type and its own dash type
  ylabel   in words with a unit in parentheses: starts with a capital letter, holds "(...)"
  svg      every PNG the script writes has an SVG of the same name written by it too
  pareto   a Pareto plot (title with "Pareto") draws its points in the one Pareto style:
           dominated #1f77b4 pt 7, front #2ca02c pt 7 (larger), infeasible #d62728 pt 2, the
           front's staircase green dashed (dt 2)
  labels   with --labels REGEX: every point label of a Pareto plot matches REGEX (names the keys)
With --run, gnuplot runs each script (terminal unknown) and prints the ranges it drew: no y axis
(and no numeric x axis) may reach below 0. Exit 1 with one line per broken rule.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

problems = []


def bad(where, what):
    problems.append(f"{where}: {what}")


def split_top(s, sep=","):
    """Split at `sep` outside quotes and parentheses."""
    out, cur, depth, q = [], "", 0, None
    for c in s:
        if q:
            cur += c
            if c == q:
                q = None
            continue
        if c in "\"'":
            q = c
        elif c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
        elif c == sep and depth == 0:
            out.append(cur)
            cur = ""
            continue
        cur += c
    out.append(cur)
    return [x.strip() for x in out]


def blocks(text):
    """The script as (output name, lines) per `set output`, the inline data blocks dropped but kept aside."""
    res, cur, name, data, inblock, dname = [], [], None, {}, False, None
    for line in text.splitlines():
        if inblock:
            if line == "EOD":
                inblock = False
            else:
                data[dname].append(line)
            continue
        m = re.match(r"^(\$\w+) << EOD$", line)
        if m:
            inblock, dname = True, m.group(1)
            data[dname] = []
            cur.append(line)
            continue
        m = re.match(r'^set output "(.*)"$', line)
        if m:
            if name is not None:
                res.append((name, cur, data))
            name, cur, data = m.group(1), [], {}
            continue
        cur.append(line)
    if name is not None:
        res.append((name, cur, data))
    return res


def check_block(src, name, lines, data, label_re):
    where = f"{os.path.basename(src)}: {name}"
    state = {"key": None, "yrange": None, "xrange": None, "offsets": None, "ylabel": None, "title": "", "xtics": None}
    n_plots = 0
    for line in lines:
        for k, pat in (("key", r"^(set key|unset key)"), ("yrange", r"^set yrange"), ("xrange", r"^set xrange"),
                       ("offsets", r"^set offsets"), ("ylabel", r"^set ylabel"), ("xtics", r"^set xtics")):
            if re.match(pat, line):
                state[k] = line
        if line.startswith("set title"):
            state["title"] = line
        if line.startswith("set multiplot layout") and "title" in line:
            state["title"] = line
        if not line.startswith("plot "):
            continue
        n_plots += 1
        p = f"{where}, plot {n_plots}"
        elems = split_top(line[5:])
        titled = [e for e in elems if " title " in e and "notitle" not in e]
        # key
        key = state["key"]
        if titled:
            if key is None or key.startswith("set key default") or (key.startswith("set key") and "inside" in key):
                bad(p, f"the legend is gnuplot's default, inside the graph ({key})")
            elif key.startswith("set key") and "outside" not in key:
                m = re.search(r"at screen ([\d.]+), screen ([\d.]+)", key)
                if not m or float(m.group(2)) > 0.05:
                    bad(p, f"the legend is not outside the graph: {key}")
        # yrange / offsets
        yr = state["yrange"] or ""
        if not re.search(r"\[0(<\*)?:\*\]", yr):
            bad(p, f"the y range does not start at 0: {yr or '(autoscaled)'}")
        off = split_top((state["offsets"] or "set offsets 0, 0, 0, 0")[len("set offsets"):])
        if len(off) == 4 and off[3] not in ("0", "graph 0", "first 0") and "<" not in yr:
            bad(p, f"a bottom offset ({off[3]}) pushes the y axis below 0")
        # xrange: exempt when the tics are an explicit list of strings (a non-numeric key)
        xt = state["xtics"] or ""
        if not re.search(r'\("', xt):
            xr = state["xrange"] or ""
            if not re.search(r"\[0(<\*)?:\*\]", xr):
                bad(p, f"a numeric x axis may start below 0: {xr or '(autoscaled)'}")
            elif "<" not in xr and len(off) == 4 and off[0] not in ("0", "graph 0", "first 0"):
                bad(p, f"a left offset ({off[0]}) pushes the x axis below 0")
        # series: distinct pt and dt
        pts, dts = {}, {}
        for e in titled:
            if "with linespoints" not in e:
                continue
            pt = re.search(r"\bpt (\d+)", e)
            dt = re.search(r"\bdt (\d+|\([\d,\s]+\))", e)
            t = re.search(r'title ("(?:[^"\\]|\\.)*")', e).group(1)
            if not pt or not dt:
                bad(p, f"series {t} has no point type or no dash type of its own: {e}")
                continue
            if pt.group(1) in pts:
                bad(p, f"series {t} has the point type of {pts[pt.group(1)]} (pt {pt.group(1)})")
            if dt.group(1) in dts:
                bad(p, f"series {t} has the dash type of {dts[dt.group(1)]} (dt {dt.group(1)})")
            pts[pt.group(1)], dts[dt.group(1)] = t, t
        # ylabel
        yl = state["ylabel"] or ""
        m = re.match(r'^set ylabel "(.*)"', yl)
        if not m or not re.match(r"^[A-Z]", m.group(1)) or not re.search(r"\([^)]+\)", m.group(1)):
            bad(p, f"the y label is not words with a unit in parentheses: {yl or '(none)'}")
        # the Pareto style
        if "Pareto" in state["title"]:
            style = {"$F": ("#1f77b4", "pt 7"), "$P": ("#2ca02c", "pt 7"), "$INF": ("#d62728", "pt 2"), "$ST": ("#2ca02c", "dt 2")}
            for e in elems:
                v = e.split()[0]
                if v in style:
                    col, mark = style[v]
                    if f'lc rgb "{col}"' not in e or mark not in e:
                        bad(p, f"{v} is not in the Pareto style ({col}, {mark}): {e}")
            if "$P" in line and "$ST" not in line and "non-dominated in all" not in line:
                bad(p, "a two-objective front without its staircase ($ST)")
            if label_re:
                if not any(v.startswith("$L") for v in data):
                    bad(p, "a Pareto plot without point labels")
                for v, rows in data.items():
                    if not v.startswith("$L"):
                        continue
                    for r in rows:
                        lab = re.search(r'"(.*)"', r)
                        if not lab or not re.search(label_re, lab.group(1)):
                            bad(p, f"point label {lab.group(1) if lab else r!r} does not name the keys (/{label_re}/)")
    return n_plots


def run_ranges(src):
    """gnuplot on the script with an unknown terminal: the drawn ranges after every plot."""
    out = []
    with open(src) as f:
        text = f.read()
    lines = []
    for line in text.splitlines():
        if line.startswith("set terminal"):
            line = "set terminal unknown"
        elif line.startswith("set output"):
            continue
        lines.append(line)
        if line.startswith("plot "):
            numeric_x = "1" if not re.search(r'set xtics \("', "\n".join(lines[-200:])) else "0"
            lines.append(f'print sprintf("RANGE %g %g {numeric_x}", GPVAL_Y_MIN, GPVAL_X_MIN)')
    with tempfile.NamedTemporaryFile("w", suffix=".gp", delete=False) as t:
        t.write("\n".join(lines) + "\n")
    try:
        r = subprocess.run(["gnuplot", t.name], capture_output=True, text=True, cwd=os.path.dirname(os.path.abspath(src)))
    finally:
        os.unlink(t.name)
    for line in r.stderr.splitlines():
        m = re.match(r"RANGE (\S+) (\S+) (\d)", line)
        if m:
            out.append((float(m.group(1)), float(m.group(2)), m.group(3) == "1"))
    if r.returncode != 0:
        bad(src, f"gnuplot failed: {r.stderr.strip().splitlines()[-1:]}")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--labels", default="")
    ap.add_argument("--run", action="store_true")
    ap.add_argument("scripts", nargs="+")
    a = ap.parse_args()
    total = 0
    for src in a.scripts:
        with open(src) as f:
            bl = blocks(f.read())
        outs = [n for n, _, _ in bl]
        for n in outs:
            if n.endswith(".png") and n[:-4] + ".svg" not in outs:
                bad(src, f"{n} has no SVG beside it")
        for n, lines, data in bl:
            total += check_block(src, n, lines, data, a.labels)
        if a.run:
            ranges = run_ranges(src)
            if not ranges:
                bad(src, "gnuplot printed no range")
            for k, (ymin, xmin, numx) in enumerate(ranges):
                if ymin < 0:
                    bad(src, f"plot {k + 1}: the y axis reaches {ymin:g}, below 0")
                if numx and xmin < 0:
                    bad(src, f"plot {k + 1}: the x axis reaches {xmin:g}, below 0")
    for p in problems:
        print("FAIL:", p)
    if total == 0:
        print("FAIL: no plot command found")
        return 1
    if not problems:
        print(f"ok: {total} plots of {len(a.scripts)} scripts follow the rules")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
