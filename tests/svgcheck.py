#!/usr/bin/env python3
"""svgcheck.py FIGURE.svg [--series N] [--titles A|B|...] [--text T]... [--no-text T]...

Checks a figure that gnuplot's svg terminal drew for isotune (tests/test_plot.sh):
- it parses as XML and its root is an <svg> element;
- --series N: it has N plotted series. gnuplot puts each series in a group
  <g id="gnuplot_plot_K"><title>TITLE</title>...; with a boxed key the group may
  appear twice, so the series are the distinct K; a series without a title
  (gnuplot titles it with its id) is not counted;
- --titles A|B|...: the series' titles, in plot order;
- --text T: some <text> element reads T (axis labels, the harmonics' labels);
- --no-text T: none does.
Prints one line per failed check (observed vs expected) and exits 1 on any.
Only the standard library (xml.etree)."""
import re
import sys
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"


def tag(e):
    return e.tag[len(SVG):] if e.tag.startswith(SVG) else e.tag


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    path = argv[1]
    series = None
    titles = None
    texts, no_texts = [], []
    i = 2
    while i < len(argv):
        a = argv[i]
        if i + 1 >= len(argv):
            print("svgcheck: %s needs a value" % a)
            return 2
        v = argv[i + 1]
        if a == "--series":
            series = int(v)
        elif a == "--titles":
            titles = v.split("|") if v else []
        elif a == "--text":
            texts.append(v)
        elif a == "--no-text":
            no_texts.append(v)
        else:
            print("svgcheck: unknown option %s" % a)
            return 2
        i += 2
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        print("%s: not valid XML: %s" % (path, e))
        return 1
    bad = 0
    if tag(root) != "svg":
        print("%s: root element: observed <%s>, expected <svg>" % (path, tag(root)))
        bad += 1
    found = {}
    for g in root.iter(SVG + "g"):
        m = re.fullmatch(r"gnuplot_plot_(\d+)", g.get("id", ""))
        if not m:
            continue
        t = g.find(SVG + "title")
        title = t.text if t is not None and t.text else ""
        # An untitled series (notitle: the batch figure's labels) is titled
        # with its id: a decoration, not a series of the key.
        if title != g.get("id"):
            found.setdefault(int(m.group(1)), title)
    observed = [found[k] for k in sorted(found)]
    if series is not None and len(observed) != series:
        print("%s: series: observed %d %s, expected %d" % (path, len(observed), observed, series))
        bad += 1
    if titles is not None and observed != titles:
        print("%s: series titles: observed %s, expected %s" % (path, observed, titles))
        bad += 1
    words = set()
    for t in root.iter(SVG + "text"):
        s = "".join(t.itertext()).strip()
        if s:
            words.add(s)
    for want in texts:
        if want not in words:
            print("%s: text %r: not found (the texts: %s)" % (path, want, sorted(words)[:60]))
            bad += 1
    for not_want in no_texts:
        if not_want in words:
            print("%s: text %r: found, expected none" % (path, not_want))
            bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
