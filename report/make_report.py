#!/usr/bin/env python3
"""Write the figure report of coulomb2d.

    python3 report/make_report.py --build BUILD --out report/generated

reads BUILD/reproductions/*/results.json (and the images and scenes they name), BUILD/bench/
(benchmark.json, plots, choose.md / choose.json), BUILD/stress/stress.json and report/errata.json,
and writes OUT/index.html and its Markdown twin OUT/README.md, with every image and scene file
copied beside them (relative links only, no external resources: viewable offline).

Every value taken from a JSON input is written into the HTML as a cell carrying
data-src="<source>#<JSON pointer>" and data-value="<the value, JSON-encoded>", so that
report/tests/check_report.py can trace each number back to its input exactly. Numbers are shown
in a short form (%.6g) when their shortest round-trip form is long; the title attribute then holds
the full value. The Markdown twin prints the full value.

Standard library only. Exit code 0 when the report was written; 1 when an input is unusable
(a results.json without "figure" or "checks", bad JSON), when --build is not a build folder or
--out cannot be replaced (its files not all ours, not writable, a mount point, ...: nothing is
written then); with --strict also when any problem was found (a missing image or scene, a test
named in errata.json that does not exist, a reproduction missing or partial). OUT is replaced
whole (safe_output.py): the earlier report stays until the new one is complete.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import html
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
from pathlib import Path

import safe_output

HERE = Path(__file__).resolve().parent
SOURCE_ROOT = HERE.parent
MARKER = ".generated-by-make_report"

# Order of the sections: the paper's figures, then anything else; denhartog has its own section.
FIGURE_ORDER = ["fig3", "fig4", "fig5", "fig6", "fig7", "fig8"]
DENHARTOG = "denhartog"

# Keys of results.json rendered by dedicated code; every other key is rendered generically.
KNOWN_KEYS = {
    "figure", "title", "caption", "summary_of_claim", "command", "scenes", "assumptions",
    "checks", "claims", "figures", "convergence", "timing_seconds", "passed", "failed",
    "regression_pins", "claims_failed", "pins_moved", "full_study",
}

STYLE = """
:root { --ok:#1b7a35; --ok-bg:#dff3e4; --bad:#a61b1b; --bad-bg:#fbe0e0; --doc:#8a5a00;
        --doc-bg:#fff0c8; --line:#d0d5dc; --muted:#5b6470; }
* { box-sizing: border-box; }
body { font: 15px/1.5 -apple-system, "Segoe UI", "DejaVu Sans", Helvetica, Arial, sans-serif;
       color:#1d232b; background:#fff; margin:0; }
main { max-width: 1180px; margin: 0 auto; padding: 1.2em 1.6em 4em; }
h1 { font-size: 1.7em; margin: .4em 0 .2em; }
h2 { font-size: 1.35em; border-bottom: 2px solid var(--line); padding-bottom: .2em; margin-top: 2.2em; }
h3 { font-size: 1.12em; margin-top: 1.6em; }
h4 { font-size: 1em; margin: 1.2em 0 .4em; color: var(--muted); }
p.lead { color: var(--muted); margin-top: 0; }
nav.toc { background:#f5f7fa; border:1px solid var(--line); border-radius:6px; padding:.5em 1em; }
nav.toc ul { margin:.2em 0; padding-left:1.2em; columns: 2; }
table { border-collapse: collapse; margin: .5em 0 1em; font-size: .92em; max-width: 100%; }
div.scroll { overflow-x: auto; max-width: 100%; }
th, td { border: 1px solid var(--line); padding: .25em .55em; text-align: left; vertical-align: top; }
th { background: #eef1f5; font-weight: 600; }
tr:nth-child(even) td { background: #fafbfc; }
td.num { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; text-align: right; white-space: nowrap; }
code, pre { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: .9em; }
pre { background: #f5f7fa; border: 1px solid var(--line); border-radius: 4px; padding: .6em .8em; overflow-x: auto; }
.verdict { display: inline-block; padding: 0 .5em; border-radius: 3px; font-weight: 600; white-space: nowrap; }
.v-ok { color: var(--ok); background: var(--ok-bg); }
.v-bad { color: var(--bad); background: var(--bad-bg); }
.v-doc { color: var(--doc); background: var(--doc-bg); }
.v-none { color: var(--muted); background: #eceff3; }
td.v-ok, td.v-bad, td.v-doc, td.v-none { font-weight: 600; }
ul.checks { margin: 0; padding-left: 1em; font-size: .88em; }
ul.checks li { white-space: nowrap; }
figure { margin: 1em 0; }
figure img { max-width: 100%; border: 1px solid var(--line); background: #fff; }
figcaption { color: var(--muted); font-size: .92em; }
blockquote { margin: .5em 0; padding: .3em 1em; border-left: 4px solid var(--line); color: #333; background: #fafbfc; }
.problems { border: 2px solid var(--bad); background: var(--bad-bg); padding: .5em 1em; border-radius: 6px; }
.counts span.verdict { margin-right: .6em; }
details summary { cursor: pointer; color: #24527a; }
table[data-table="errata"] { width: 100%; }
table[data-table="errata"] td:nth-child(3) { width: 27%; }
table[data-table="errata"] td:nth-child(4) { width: 38%; }
table[data-table="errata"] td:nth-child(5) { width: 22%; }
table[data-table="errata"] code { overflow-wrap: anywhere; }
dl.meta { display: grid; grid-template-columns: max-content auto; gap: .15em 1em; }
dl.meta dt { font-weight: 600; }
dl.meta dd { margin: 0; }
"""

VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "param",
        "source", "track", "wbr"}


# --------------------------------------------------------------------------------------------
# values: short and full forms, JSON pointers


def full_form(v) -> str:
    """The exact text of a JSON value: shortest round-trip form for floats."""
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if math.isnan(v):
            return "NaN"
        if math.isinf(v):
            return "Infinity" if v > 0 else "-Infinity"
        return repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return v
    return json.dumps(v, separators=(", ", ": "), ensure_ascii=False, allow_nan=True)


def short_form(v) -> str:
    """What a table shows: the full form unless it is a long float, then %.6g."""
    if v is None:
        return "—"
    if isinstance(v, float) and math.isfinite(v):
        r = repr(v)
        if len(r) > 10:
            return "%.6g" % v
        return r
    return full_form(v)


def is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def encode_value(v) -> str:
    return json.dumps(v, ensure_ascii=False, allow_nan=True, separators=(",", ":"))


def pointer(*parts) -> str:
    out = ""
    for p in parts:
        out += "/" + str(p).replace("~", "~0").replace("/", "~1")
    return out


def esc(s) -> str:
    return html.escape(str(s), quote=True)


def md_esc(s) -> str:
    """Text for a Markdown table cell or paragraph."""
    s = str(s).replace("\r", "")
    s = s.replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ")
    s = s.replace("<", "&lt;").replace(">", "&gt;")
    return s


def slug(s: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", s.lower()).strip("-") or "x"


def verdict_class(v) -> str:
    t = str(v).strip().lower().replace("_", " ").replace("-", " ") if v is not None else ""
    if t in ("pass", "passed", "reproduced", "ok", "agree", "agrees", "yes", "true", "held"):
        return "v-ok"
    if t in ("fail", "failed", "not reproduced", "disagree", "disagrees", "no", "false", "moved"):
        return "v-bad"
    if t.startswith("documented") or t in ("discrepancy", "partly reproduced", "partially reproduced"):
        return "v-doc"
    return "v-none"


def verdict_symbol(v) -> str:
    return {"v-ok": "✅", "v-bad": "❌", "v-doc": "⚠️"}.get(verdict_class(v), "•")


# --------------------------------------------------------------------------------------------
# the document: HTML and Markdown written side by side


class Cell:
    """One table cell. value is a JSON value traced to src (source#pointer), or plain text."""

    def __init__(self, value=None, src=None, *, text=None, html_text=None, md=None,
                 verdict=False, key=None):
        self.value, self.src, self.text = value, src, text
        self.html_text, self.md, self.verdict, self.key = html_text, md, verdict, key

    def to_html(self, tag="td") -> str:
        attrs = []
        classes = []
        if self.key:
            attrs.append(f'data-key="{esc(self.key)}"')
        if self.src is not None:
            attrs.append(f'data-src="{esc(self.src)}"')
            attrs.append(f'data-value="{esc(encode_value(self.value))}"')
            shown = short_form(self.value)
            full = full_form(self.value)
            if shown != full:
                attrs.append(f'title="{esc(full)}"')
            body = esc(shown)
            if is_number(self.value):
                classes.append("num")
        elif self.html_text is not None:
            body = self.html_text
        else:
            body = esc(self.text if self.text is not None else "")
        if self.verdict:
            classes.append(verdict_class(self.value if self.src is not None else self.text))
        if classes:
            attrs.insert(0, f'class="{" ".join(classes)}"')
        a = (" " + " ".join(attrs)) if attrs else ""
        return f"<{tag}{a}>{body}</{tag}>"

    def to_md(self) -> str:
        if self.md is not None:
            return self.md
        if self.src is not None:
            s = md_esc(full_form(self.value)) if self.value is not None else "—"
            if self.verdict:
                s = f"{verdict_symbol(self.value)} {s}"
            return s
        s = md_esc(self.text if self.text is not None else "")
        if self.verdict:
            s = f"{verdict_symbol(self.text)} {s}"
        return s


class Doc:
    def __init__(self):
        self.h: list[str] = []
        self.m: list[str] = []
        self.toc: list[tuple[int, str, str]] = []

    def raw(self, html_text="", md_text=None):
        if html_text:
            self.h.append(html_text)
        if md_text is not None:
            self.m.append(md_text)

    def heading(self, level: int, text: str, anchor: str | None = None, toc=True):
        anchor = anchor or slug(text)
        self.h.append(f'<h{level} id="{esc(anchor)}">{esc(text)}</h{level}>')
        self.m.append(f'\n<a id="{anchor}"></a>\n\n{"#" * level} {md_esc(text)}\n')
        if toc and level <= 3:
            self.toc.append((level, text, anchor))

    def para(self, text: str, cls: str | None = None):
        c = f' class="{cls}"' if cls else ""
        self.h.append(f"<p{c}>{esc(text)}</p>")
        self.m.append(md_esc(text) + "\n")

    def para_html(self, html_text: str, md_text: str):
        self.h.append(f"<p>{html_text}</p>")
        self.m.append(md_text + "\n")

    def quote(self, text: str, label: str | None = None):
        lab = f"<strong>{esc(label)}</strong> " if label else ""
        self.h.append(f"<blockquote>{lab}{esc(text)}</blockquote>")
        lab_md = f"**{md_esc(label)}** " if label else ""
        self.m.append(f"> {lab_md}{md_esc(text)}\n")

    def code(self, text: str):
        self.h.append(f"<pre><code>{esc(text)}</code></pre>")
        self.m.append(f"```sh\n{text}\n```\n")

    def table(self, header: list[str], rows: list[list[Cell]], attrs: dict | None = None,
              row_attrs: list[dict] | None = None):
        a = "".join(f' {k}="{esc(v)}"' for k, v in (attrs or {}).items())
        out = [f'<div class="scroll"><table{a}>', "<thead><tr>"]
        out += [f"<th>{esc(c)}</th>" for c in header]
        out.append("</tr></thead><tbody>")
        for i, row in enumerate(rows):
            ra = row_attrs[i] if row_attrs and i < len(row_attrs) else {}
            ra_s = "".join(f' {k}="{esc(v)}"' for k, v in ra.items())
            out.append(f"<tr{ra_s}>" + "".join(c.to_html() for c in row) + "</tr>")
        out.append("</tbody></table></div>")
        self.h.append("".join(out))
        md = ["| " + " | ".join(md_esc(c) for c in header) + " |",
              "|" + "|".join("---" for _ in header) + "|"]
        for row in rows:
            md.append("| " + " | ".join(c.to_md() or " " for c in row) + " |")
        self.m.append("\n".join(md) + "\n")


# --------------------------------------------------------------------------------------------
# the report


class Report:
    def __init__(self, build: Path, out: Path, source: Path):
        self.build, self.out, self.source = build, out, source
        self.problems: list[str] = []
        self.doc = Doc()
        self.figures: list[dict] = []  # loaded results.json, with "_dir" and "_name"
        self.copied: dict[Path, str] = {}

    # ---- inputs

    def warn(self, msg: str):
        self.problems.append(msg)
        print(f"make_report: warning: {msg}", file=sys.stderr)

    def load_json(self, path: Path):
        text = path.read_text(encoding="utf-8")
        # Google Benchmark writes -NaN for a negative NaN; Python's json knows only NaN.
        text = re.sub(r"(?<![\w\"])-NaN\b", "NaN", text)
        return json.loads(text)

    def check_reproductions(self, base: Path, found: list[Path]):
        """Missing or partial reproductions are problems (--strict fails on them): a figure whose
        executable is in the build but whose results.json is not, a figure folder without
        results.json (an interrupted or failed reproduce of an older version), a staging folder
        (a reproduction being written, or killed), no results at all."""
        have = {p.parent.name for p in found}
        if not found:
            self.warn(f"no reproduction results in {base} (run them first: "
                      f"ctest --test-dir {self.build} -L reproduction)")
        figure_files = {".png", ".svg", ".dat", ".gp"}
        for d in sorted(base.iterdir()) if base.is_dir() else []:
            if not d.is_dir() or d.name == "CMakeFiles":
                continue
            if re.fullmatch(r".+\.partial-\d+", d.name):
                self.warn(f"{d}: a staging folder: a reproduction is being written or was killed")
            elif d.name not in have and any(f.suffix in figure_files for f in d.rglob("*")):
                self.warn(f"{d}: figure files without results.json (an interrupted or failed "
                          f"reproduction): left out of the report")
        for fig in FIGURE_ORDER + [DENHARTOG, "beyond_timeseries"]:
            if (self.build / "bin" / fig).is_file() and fig not in have:
                self.warn(f"{fig}: built ({self.build / 'bin' / fig}) but {base / fig / 'results.json'} "
                          f"does not exist: the reproduction has not run")

    def load_figures(self):
        base = self.build / "reproductions"
        found = sorted(base.glob("*/results.json")) if base.is_dir() else []
        self.check_reproductions(base, found)
        for path in found:
            try:
                data = self.load_json(path)
            except (OSError, ValueError) as e:
                raise SystemExit(f"make_report: error: {path}: not valid JSON: {e}")
            if not isinstance(data, dict):
                raise SystemExit(f"make_report: error: {path}: the top level must be an object")
            for key in ("figure", "checks"):
                if key not in data:
                    raise SystemExit(f"make_report: error: {path}: required key '{key}' is missing")
            if not isinstance(data["checks"], list) or not all(isinstance(c, dict) for c in data["checks"]):
                raise SystemExit(f"make_report: error: {path}: 'checks' must be a list of objects")
            if not isinstance(data["figure"], str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", data["figure"]):
                raise SystemExit(f"make_report: error: {path}: 'figure' must be a simple name")
            if path.parent.name not in (data["figure"], data["figure"] + "-full"):
                self.warn(f"{path}: figure '{data['figure']}' differs from its folder name '{path.parent.name}'")
            data["_dir"] = path.parent
            data["_name"] = path.parent.name
            self.figures.append(data)
        names = [f["_name"] for f in self.figures]

        def order(f):
            # a full study (folder <figure>-full, --full) right after its figure
            n = f["_name"]
            base = n[:-5] if n.endswith("-full") else n
            if base in FIGURE_ORDER:
                return (0, FIGURE_ORDER.index(base), n)
            if base == DENHARTOG:
                return (2, 0, n)
            return (1, 0, n)

        self.figures.sort(key=order)
        return names

    def copy_file(self, src: Path, dest_rel: str) -> str:
        """Copy src into the report folder as dest_rel (a relative POSIX path); return it."""
        src = src.resolve()
        if src in self.copied:
            return self.copied[src]
        dest = self.out / dest_rel
        n = 1
        while dest.exists():
            stem, suffix = Path(dest_rel).stem, Path(dest_rel).suffix
            dest_rel = str(Path(dest_rel).with_name(f"{stem}-{n}{suffix}").as_posix())
            dest = self.out / dest_rel
            n += 1
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, dest)
        self.copied[src] = dest_rel
        return dest_rel

    def image(self, folder: Path, name, prefix: str, what: str) -> str | None:
        """Copy an image named relative to folder; the report-relative path or None."""
        if not isinstance(name, str) or not name:
            return None
        p = Path(name)
        src = p if p.is_absolute() else folder / p
        if not src.is_file():
            self.warn(f"{what}: image '{name}' not found (looked for {src})")
            return None
        parts = [q for q in Path(name).parts if q not in ("..", ".", "/")] if not p.is_absolute() else [p.name]
        rel = "/".join([prefix] + parts)
        return self.copy_file(src, rel)

    # ---- pieces

    def figure_block(self, entries, folder: Path, prefix: str, what: str):
        """figures: [{"png", "svg", "caption"}]: the PNG shown, the SVG linked (or shown)."""
        if not isinstance(entries, list):
            return
        for i, e in enumerate(entries):
            if isinstance(e, str):
                e = {"png": e} if e.lower().endswith(".png") else {"svg": e}
            if not isinstance(e, dict):
                continue
            png = self.image(folder, e.get("png"), prefix, f"{what} figure {i}")
            svg = self.image(folder, e.get("svg"), prefix, f"{what} figure {i}")
            caption = e.get("caption") or e.get("title") or ""
            shown = png or svg
            if not shown:
                if e.get("png") or e.get("svg"):
                    self.doc.raw(f'<p class="problems">missing image: {esc(e.get("png") or e.get("svg"))}</p>',
                                 f"**missing image:** `{e.get('png') or e.get('svg')}`\n")
                continue
            links_h, links_m = [], []
            if png:
                links_h.append(f'<a href="{esc(png)}">PNG</a>')
                links_m.append(f"[PNG]({png})")
            if svg:
                links_h.append(f'<a href="{esc(svg)}">SVG</a>')
                links_m.append(f"[SVG]({svg})")
            for k, v in e.items():  # the data and the gnuplot script beside a figure
                if k in ("png", "svg", "caption", "title") or not isinstance(v, str):
                    continue
                src_file = Path(v) if Path(v).is_absolute() else folder / v
                if src_file.is_file() and src_file.stat().st_size <= 20_000_000:
                    parts = [q for q in Path(v).parts if q not in ("..", ".", "/")] if not Path(v).is_absolute() else [Path(v).name]
                    rel = self.copy_file(src_file, "/".join([prefix] + parts))
                    links_h.append(f'<a href="{esc(rel)}">{esc(k)}</a>')
                    links_m.append(f"[{md_esc(k)}]({rel})")
            alt = caption or Path(shown).name
            self.doc.raw(
                f'<figure><img src="{esc(shown)}" alt="{esc(alt)}" loading="lazy">'
                f'<figcaption>{esc(caption)} ({" · ".join(links_h)})</figcaption></figure>',
                f"![{md_esc(alt)}]({shown})\n\n*{md_esc(caption)}* ({' · '.join(links_m)})\n")

    def generic(self, value, src_name: str, ptr: str, title: str | None, depth: int = 0):
        """Render any JSON value: list of objects -> table, object of scalars -> key/value table."""
        def scalar(v):
            return v is None or isinstance(v, (str, int, float, bool))

        src = lambda p: f"{src_name}#{p}"
        if title:
            self.doc.heading(min(4 + depth, 6), title, anchor=slug(f"{src_name}-{ptr}"), toc=False)
        if isinstance(value, (list, dict)) and not value:
            self.doc.para("(none)")
        elif scalar(value):
            self.doc.table(["value"], [[Cell(value, src(ptr), key="value")]],
                           attrs={"data-table": "generic", "data-source": src_name})
        elif isinstance(value, list) and value and all(isinstance(r, dict) for r in value):
            cols: list[str] = []
            for r in value:
                for k in r:
                    if k not in cols:
                        cols.append(k)
            rows = []
            for i, r in enumerate(value):
                row = []
                for k in cols:
                    if k not in r:
                        row.append(Cell(text=""))
                    elif scalar(r[k]):
                        row.append(Cell(r[k], src(pointer_join(ptr, i, k)), key=k,
                                        verdict=(k in ("verdict", "status"))))
                    else:
                        row.append(Cell(text=full_form(r[k])))
                rows.append(row)
            self.doc.table(cols, rows, attrs={"data-table": "generic", "data-source": src_name,
                                              "data-pointer": ptr})
        elif isinstance(value, list) and all(scalar(v) for v in value):
            rows = [[Cell(text=str(i)), Cell(v, src(pointer_join(ptr, i)), key="value")]
                    for i, v in enumerate(value)]
            self.doc.table(["#", "value"], rows, attrs={"data-table": "generic", "data-source": src_name,
                                                        "data-pointer": ptr})
        elif isinstance(value, list) and value and all(isinstance(v, list) and all(scalar(x) for x in v) for v in value):
            width = max(len(v) for v in value)
            rows = [[Cell(x, src(pointer_join(ptr, i, j))) for j, x in enumerate(v)]
                    + [Cell(text="")] * (width - len(v)) for i, v in enumerate(value)]
            self.doc.table([str(j) for j in range(width)], rows,
                           attrs={"data-table": "generic", "data-source": src_name, "data-pointer": ptr})
        elif isinstance(value, dict):
            simple = [(k, v) for k, v in value.items() if scalar(v)]
            nested = [(k, v) for k, v in value.items() if not scalar(v)]
            if simple:
                rows = [[Cell(text=k), Cell(v, src(pointer_join(ptr, k)), key=k)] for k, v in simple]
                self.doc.table(["key", "value"], rows, attrs={"data-table": "generic",
                                                              "data-source": src_name, "data-pointer": ptr})
            for k, v in nested:
                if depth >= 3:
                    self.doc.code(json.dumps(v, indent=1, allow_nan=True)[:4000])
                else:
                    self.generic(v, src_name, pointer_join(ptr, k), k, depth + 1)
        else:
            self.doc.code(json.dumps(value, indent=1, allow_nan=True)[:4000])

    # ---- sections

    def summary(self):
        d = self.doc
        d.heading(2, "Summary: every claim of the paper", anchor="summary")
        claims = []
        for f in self.figures:
            for i, c in enumerate(f.get("claims") or []):
                if isinstance(c, dict):
                    claims.append((f, i, c))
        counts: dict[str, int] = {}
        for _, _, c in claims:
            v = str(c.get("verdict"))
            counts[v] = counts.get(v, 0) + 1
        check_counts: dict[str, int] = {}
        for f in self.figures:
            for c in f["checks"]:
                v = str(c.get("verdict"))
                check_counts[v] = check_counts.get(v, 0) + 1
        if not self.figures:
            d.raw('<p class="problems">No reproduction results found: no '
                  f'<code>{esc(self.build)}/reproductions/*/results.json</code>. Run the reproductions '
                  '(<code>ctest --test-dir build -L reproduction</code>) and write the report again.</p>',
                  f"**No reproduction results found** (no `reproductions/*/results.json` in the build "
                  f"folder). Run the reproductions (`ctest --test-dir build -L reproduction`) and write "
                  f"the report again.\n")
            return

        def count_line(cnt, what):
            h = " ".join(f'<span class="verdict {verdict_class(k)}">{esc(k)}: {n}</span>'
                         for k, n in sorted(cnt.items()))
            m = ", ".join(f"{verdict_symbol(k)} {k}: {n}" for k, n in sorted(cnt.items()))
            d.raw(f'<p class="counts"><strong>{esc(what)}</strong> {h}</p>',
                  f"**{what}** {m}\n")

        count_line(counts, f"{len(claims)} claims:")
        count_line(check_counts, f"{sum(check_counts.values())} checks:")
        rows, rattrs = [], []
        for f, i, c in claims:
            fn = f["_name"]
            p = lambda k: f"{fn}#{pointer('claims', i, k)}"
            row = [Cell(html_text=f'<a href="#fig-{esc(fn)}">{esc(fn)}</a>', md=f"[{fn}](#fig-{fn})")]
            for k in ("claim", "paper", "ours"):
                row.append(Cell(c.get(k), p(k), key=k) if k in c else Cell(text=""))
            row.append(Cell(c.get("verdict"), p("verdict"), key="verdict", verdict=True)
                       if "verdict" in c else Cell(text="—", verdict=True))
            rows.append(row)
            rattrs.append({"data-figure": fn, "data-claim": str(i)})
        if rows:
            d.table(["figure", "claim", "paper", "ours", "verdict"], rows,
                    attrs={"data-table": "summary-claims"}, row_attrs=rattrs)
        else:
            d.para("No results.json lists any claims yet.")
        # per figure: checks at a glance
        rows = []
        for f in self.figures:
            fn = f["_name"]
            cnt = {}
            for c in f["checks"]:
                k = verdict_class(c.get("verdict"))
                cnt[k] = cnt.get(k, 0) + 1
            row = [Cell(html_text=f'<a href="#fig-{esc(fn)}">{esc(fn)}</a>', md=f"[{fn}](#fig-{fn})"),
                   Cell(f.get("title"), f"{fn}#/title") if "title" in f else Cell(text="")]
            for k in ("v-ok", "v-bad", "v-doc"):
                n = cnt.get(k, 0)
                row.append(Cell(html_text=f'<span class="verdict {k}">{n}</span>' if n else "0", md=str(n)))
            row.append(Cell(f.get("passed"), f"{fn}#/passed") if "passed" in f else Cell(text=""))
            row.append(Cell(f.get("failed"), f"{fn}#/failed") if "failed" in f else Cell(text=""))
            row.append(Cell(f.get("timing_seconds"), f"{fn}#/timing_seconds")
                       if "timing_seconds" in f else Cell(text=""))
            rows.append(row)
        d.table(["figure", "title", "checks pass", "fail", "documented discrepancy",
                 "passed (reported)", "failed (reported)", "time / s"], rows,
                attrs={"data-table": "summary-figures"})

    def fold_begin(self, summary: str):
        """A folded part (details/summary) in both the page and its Markdown twin."""
        self.doc.raw(f"<details><summary>{esc(summary)}</summary>",
                     f"<details><summary>{md_esc(summary)}</summary>\n")

    def fold_end(self):
        self.doc.raw("</details>", "</details>\n")

    def claims_table(self, f: dict):
        """Each claim with the checks it rests on (and how they came out) and its computed verdict."""
        fn = f["_name"]
        src = lambda *parts: f"{fn}#{pointer(*parts)}"
        claims = f.get("claims") or []
        if not (isinstance(claims, list) and claims):
            self.doc.para("This reproduction states no claim.")
            return
        verdict_of = {c.get("name"): c.get("verdict") for c in f["checks"] if isinstance(c, dict)}
        rows = []
        for i, c in enumerate(claims):
            if not isinstance(c, dict):
                continue
            row = []
            for k in ("claim", "paper", "ours"):
                row.append(Cell(c.get(k), src("claims", i, k), key=k) if k in c else Cell(text=""))
            row.append(Cell(c.get("verdict"), src("claims", i, "verdict"), key="verdict", verdict=True)
                       if "verdict" in c else Cell(text="—", verdict=True))
            names = [e.get("name") if isinstance(e, dict) else str(e) for e in c.get("checks") or []]
            items_h, items_m = [], []
            for n in names:
                v = verdict_of.get(n, "missing")
                items_h.append(f'<li><a href="#{esc(fn)}-check-{esc(slug(str(n)))}"><code>{esc(n)}</code></a> '
                               f'<span class="verdict {verdict_class(v)}">{esc(v)}</span></li>')
                items_m.append(f"`{md_esc(n)}` {verdict_symbol(v)}")
            row.append(Cell(html_text="<ul class=\"checks\">" + "".join(items_h) + "</ul>" if names
                            else "<em>none</em>", md="; ".join(items_m) or "none", key="checks"))
            row.append(Cell(c.get("explanation"), src("claims", i, "explanation"), key="explanation")
                       if "explanation" in c else Cell(text=""))
            rows.append(row)
        self.doc.table(["claim", "paper", "measured", "verdict", "the checks it rests on", "why"], rows,
                       attrs={"data-table": "claims", "data-figure": fn})

    def pins_table(self, f: dict):
        fn = f["_name"]
        pins = f.get("regression_pins") or []
        if not (isinstance(pins, list) and pins):
            return
        self.doc.heading(3, "Regression pins (decide no verdict)", anchor=f"{fn}-pins", toc=False)
        self.doc.para("The program's own earlier output, pinned so that a change shows: not evidence for any "
                      "claim above. A moved pin makes the reproduction exit 1 until it is reviewed.")
        cols = ["name", "value", "pinned", "tolerance", "status", "note"]
        rows = [[Cell(p[k], f"{fn}#{pointer('regression_pins', i, k)}", key=k, verdict=(k == "status"))
                 if k in p else Cell(text="") for k in cols]
                for i, p in enumerate(pins) if isinstance(p, dict)]
        self.doc.table(cols, rows, attrs={"data-table": "pins", "data-figure": fn})

    def figure_section(self, f: dict):
        d = self.doc
        fn = f["_name"]
        folder: Path = f["_dir"]
        src = lambda *parts: f"{fn}#{pointer(*parts)}"
        title = f.get("title") or fn
        if fn.endswith("-full"):
            title += " (full study)"
        if fn in (DENHARTOG, DENHARTOG + "-full"):
            d.heading(2, f"Den Hartog: {title}" if title != fn else "Den Hartog chart and agreement",
                      anchor=f"fig-{fn}")
        else:
            d.heading(2, f"{fn}: {title}" if title != fn else fn, anchor=f"fig-{fn}")
        d.raw(f'<section data-figure="{esc(fn)}">', None)
        # 1. the paper's caption, our figure, the claims with their checks
        if f.get("caption"):
            d.quote(str(f["caption"]), "The paper's caption:")
        conv = f.get("convergence") if isinstance(f.get("convergence"), dict) else {}
        conv_images = set()
        for e in conv.get("figures") or []:
            if isinstance(e, dict):
                conv_images |= {e.get("png"), e.get("svg")} - {None}
        own = [e for e in (f.get("figures") or [])
               if not (isinstance(e, dict) and ({e.get("png"), e.get("svg")} & conv_images))]
        if own:
            self.figure_block(own, folder, fn, fn)
        if f.get("summary_of_claim"):
            d.para(str(f["summary_of_claim"]))
        d.heading(3, "Claims and the evidence they rest on", anchor=f"{fn}-claims", toc=False)
        self.claims_table(f)
        self.pins_table(f)
        # 2. the details, folded
        checks = f["checks"]
        n_fail = sum(1 for c in checks if isinstance(c, dict) and c.get("verdict") != "pass")
        d.heading(3, "Checks", anchor=f"{fn}-checks", toc=False)
        self.fold_begin(f"{len(checks)} checks, {n_fail} failed: name, value, tolerance, verdict, "
                        f"what each compares and why its tolerance")
        self.checks_table(f)
        self.fold_end()
        assumptions = f.get("assumptions") or []
        if isinstance(assumptions, list) and assumptions:
            d.heading(3, "Assumptions where the paper is silent", anchor=f"{fn}-assumptions", toc=False)
            cols = ["name", "value", "why", "sensitivity"]
            for a in assumptions:
                if isinstance(a, dict):
                    cols += [k for k in a if k not in cols]
            rows = []
            for i, a in enumerate(assumptions):
                if not isinstance(a, dict):
                    continue
                rows.append([Cell(a[k], src("assumptions", i, k), key=k)
                             if k in a and not isinstance(a[k], (dict, list))
                             else Cell(text=full_form(a[k]) if k in a else "") for k in cols])
            d.table(cols, rows, attrs={"data-table": "assumptions", "data-figure": fn})
        if conv:
            d.heading(3, "Convergence", anchor=f"{fn}-convergence", toc=False)
            if conv.get("figures"):
                self.figure_block(conv["figures"], folder, fn, f"{fn} convergence")
            labels = {"alpha": "Xia (per-component weight) against exact, over alpha",
                      "alpha_isotropic": "Xia's isotropic variant against exact, over alpha",
                      "alpha_reference": "the exact reference of the alpha sweeps",
                      "points": "every alpha point (integrator-converged or not, with its runs)",
                      "fits": "fitted rates per scene and weight",
                      "dt_rk4": "rk4 on Xia's model, over dt",
                      "rtol_dopri5": "dopri5 on Xia's model, over rtol",
                      "dt_moreau": "Moreau-Jean on the exact model, over dt",
                      "rtol_event": "the event solver of the exact model, over rtol",
                      "reference_solvers": "reference solutions of the step sweeps",
                      "orders": "observed orders (fitted log-log slopes)"}
            simple = [k for k, v in conv.items() if k != "figures" and not isinstance(v, (dict, list))]
            self.fold_begin("the convergence tables")
            if simple:
                d.heading(4, "study settings", anchor=f"{fn}-convergence-settings", toc=False)
                d.table(["key", "value"], [[Cell(text=k), Cell(conv[k], src("convergence", k), key=k)]
                                           for k in simple],
                        attrs={"data-table": "generic", "data-source": fn})
            for k, v in conv.items():
                if k == "figures" or k in simple:
                    continue
                self.generic(v, fn, pointer("convergence", k), labels.get(k, k.replace("_", " ")))
            self.fold_end()
        scenes = f.get("scenes") or []
        if isinstance(scenes, list) and scenes:
            d.heading(3, "Scenes and what each run gave", anchor=f"{fn}-scenes", toc=False)
            self.fold_begin(f"{len(scenes)} runs: solver, status, orbit, extremes, stops, stick "
                            f"intervals, the scene files")
            self.scenes_part(f, scenes)
            self.fold_end()
        extra = [k for k in f if k not in KNOWN_KEYS and not k.startswith("_")]
        if extra:
            d.heading(3, "Other values", anchor=f"{fn}-other", toc=False)
            self.fold_begin(", ".join(k.replace("_", " ") for k in extra))
            simple = [k for k in extra if not isinstance(f[k], (dict, list))]
            if simple:
                d.table(["key", "value"], [[Cell(text=k), Cell(f[k], src(k), key=k)] for k in simple],
                        attrs={"data-table": "generic", "data-source": fn})
            for k in extra:
                if k not in simple:
                    self.generic(f[k], fn, pointer(k), k.replace("_", " "))
            self.fold_end()
        if f.get("command"):
            d.heading(3, "Regenerate", anchor=f"{fn}-command", toc=False)
            d.code(str(f["command"]))
        d.raw("</section>", None)

    def scenes_part(self, f: dict, scenes: list):
        d = self.doc
        fn = f["_name"]
        folder: Path = f["_dir"]
        src = lambda *parts: f"{fn}#{pointer(*parts)}"
        cols = []
        for s in scenes:
            if isinstance(s, dict):
                for k in s:
                    if k not in cols and not isinstance(s[k], (dict, list)):
                        cols.append(k)
        rows, texts = [], []
        for i, s in enumerate(scenes):
            if not isinstance(s, dict):
                continue
            row = []
            for k in cols:
                if k not in s:
                    row.append(Cell(text=""))
                elif k == "file" and isinstance(s[k], str):
                    rel = self.scene_file(folder, s[k], fn)
                    if rel:
                        row.append(Cell(html_text=f'<a href="{esc(rel)}">{esc(Path(s[k]).name)}</a>',
                                        md=f"[{md_esc(Path(s[k]).name)}]({rel})", key="file"))
                        texts.append((rel, (self.out / rel).read_text(encoding="utf-8", errors="replace")))
                    else:
                        row.append(Cell(s[k], src("scenes", i, k), key=k))
                else:
                    row.append(Cell(s[k], src("scenes", i, k), key=k))
            rows.append(row)
        d.table(cols, rows, attrs={"data-table": "scenes", "data-figure": fn})
        self.scene_readings(fn, scenes)
        seen = set()
        for rel, text in texts:
            if rel in seen:
                continue
            seen.add(rel)
            d.raw(f"<details><summary>{esc(Path(rel).name)}</summary><pre><code>{esc(text)}</code></pre></details>",
                  None)

    def scene_readings(self, fn: str, scenes: list):
        """The nested parts of the scene entries (e.g. "summary"): one row per reading, one
        column per scene; lists of objects (stick intervals) in collapsed tables below."""
        flat: dict[str, dict[int, tuple[str, object]]] = {}
        lists: list[tuple[str, str, object]] = []

        def walk(i, v, key, ptr):
            if isinstance(v, dict):
                for k, x in v.items():
                    walk(i, x, f"{key}.{k}" if key else k, pointer_join(ptr, k))
            elif isinstance(v, list):
                lists.append((f"{scenes[i].get('name', i)}: {key}", ptr, v))
            else:
                flat.setdefault(key, {})[i] = (ptr, v)

        for i, sc in enumerate(scenes):
            if isinstance(sc, dict):
                for k, v in sc.items():
                    if isinstance(v, (dict, list)):
                        walk(i, v, "" if k == "summary" else k, pointer("scenes", i, k))
        if not flat and not lists:
            return
        idx = [i for i, sc in enumerate(scenes) if isinstance(sc, dict)]
        if flat:
            rows = []
            for key, per in flat.items():
                row = [Cell(text=key)]
                for i in idx:
                    row.append(Cell(per[i][1], f"{fn}#{per[i][0]}", key=key) if i in per else Cell(text=""))
                rows.append(row)
            self.doc.heading(4, "What each scene's run gave", anchor=f"{fn}-scene-readings", toc=False)
            self.doc.table(["reading"] + [str(scenes[i].get("name", i)) for i in idx], rows,
                           attrs={"data-table": "scene-readings", "data-figure": fn})
        for title, ptr, v in lists:
            if not v:
                continue
            self.doc.raw(f"<details><summary>{esc(title)} ({len(v)})</summary>", None)
            self.generic(v, fn, ptr, None)
            self.doc.raw("</details>", None)

    def scene_file(self, folder: Path, name: str, fn: str) -> str | None:
        p = Path(name)
        candidates = [p] if p.is_absolute() else [folder / p, self.source / p,
                                                  self.source / "reproductions" / p,
                                                  self.source / "reproductions" / "scenes" / p]
        for c in candidates:
            if c.is_file():
                return self.copy_file(c, f"{fn}/scenes/{p.name}")
        self.warn(f"{fn}: scene file '{name}' not found")
        return None

    def checks_table(self, f: dict):
        fn = f["_name"]
        checks = f["checks"]
        if not checks:
            self.doc.para("This reproduction lists no checks.")
            return
        cols = ["name", "value", "expected", "tolerance", "verdict", "kind", "note"]
        if any("relation" in c for c in checks):
            cols.insert(3, "relation")
        extra = []
        for c in checks:
            extra += [k for k in c if k not in cols and k not in extra]
        rows, rattrs = [], []
        for i, c in enumerate(checks):
            row = []
            for k in cols + extra:
                if k not in c:
                    row.append(Cell(text="", key=None, verdict=(k == "verdict")))
                elif isinstance(c[k], (dict, list)):
                    row.append(Cell(c[k], f"{fn}#{pointer('checks', i, k)}", key=k))
                else:
                    row.append(Cell(c[k], f"{fn}#{pointer('checks', i, k)}", key=k, verdict=(k == "verdict")))
            rows.append(row)
            rattrs.append({"data-check": str(i), "id": f"{fn}-check-{slug(str(c.get('name', i)))}"})
        self.doc.table(cols + extra, rows, attrs={"data-table": "checks", "data-figure": fn},
                       row_attrs=rattrs)

    def benchmarks(self):
        d = self.doc
        d.heading(2, "Work-precision: what each accuracy costs", anchor="benchmarks")
        bench = self.build / "bench"
        bj = bench / "benchmark.json"
        have_any = False
        cmd_hint = ("ctest --test-dir build -L benchmark   # smoke run, seconds\n"
                    "./scripts/bench.sh                    # the full grid (minutes)")
        if bench.is_dir():
            # the plots
            imgs = sorted(p for p in bench.rglob("*") if p.suffix.lower() in (".png", ".svg") and p.is_file())
            by_stem: dict[Path, dict] = {}
            for p in imgs:
                by_stem.setdefault(p.with_suffix(""), {})[p.suffix.lower()[1:]] = str(p.relative_to(bench))
            if by_stem:
                have_any = True
                d.heading(3, "Diagrams", anchor="bench-diagrams", toc=False)
                entries = [dict(v, caption=k.name.replace("_", " ")) for k, v in sorted(by_stem.items())]
                self.figure_block(entries, bench, "bench", "bench")
            # what to choose: choose.json as a table (choose.md only when there is no JSON)
            grid = self.bench_grid(bj)
            cj, cm = bench / "choose.json", bench / "choose.md"
            if cj.is_file() or cm.is_file():
                have_any = True
                d.heading(3, "What to choose for which accuracy", anchor="choose", toc=False)
                d.para(grid)
            if cj.is_file():
                try:
                    self.choose_table(self.load_json(cj))
                except ValueError as e:
                    self.warn(f"{cj}: not valid JSON: {e}")
            elif cm.is_file():
                text = cm.read_text(encoding="utf-8", errors="replace")
                d.raw(markdown_to_html(text), text.strip() + "\n")
            if bj.is_file():
                have_any = True
                try:
                    data = self.load_json(bj)
                except ValueError as e:
                    self.warn(f"{bj}: not valid JSON: {e}")
                    data = None
                if isinstance(data, dict):
                    self.benchmark_tables(data)
        if not have_any:
            d.raw('<p><span class="verdict v-none">benchmarks not run</span> — nothing in '
                  f'<code>{esc(self.build)}/bench/</code>. Run them with:</p>',
                  f"**Benchmarks not run** — nothing in `bench/` of the build folder. Run them with:\n")
            d.code(cmd_hint)

    def bench_grid(self, bj: Path) -> str:
        """Which grid the benchmark results come from: the context's "grid" when work_precision
        writes one, else inferred from the number of cases (the smoke grid has a few dozen, the
        full grid of scripts/bench.sh several hundred)."""
        try:
            data = self.load_json(bj) if bj.is_file() else None
        except ValueError:
            data = None
        if not isinstance(data, dict):
            return "The grid these results come from is unknown (no benchmark.json beside them)."
        grid = (data.get("context") or {}).get("grid")
        names = {str(b.get("run_name", b.get("name"))) for b in data.get("benchmarks") or []
                 if isinstance(b, dict)}
        if grid:
            how = f"the {grid} grid (work_precision's context)"
        else:
            how = ("the full grid of scripts/bench.sh" if len(names) > 200 else
                   "the smoke grid of ctest bench_smoke, not the full grid") + \
                  f" (inferred from its {len(names)} cases)"
        tail = "" if "full" in how and "not" not in how else (
            " Its picks are from a thin grid and may differ from the full grid's: run scripts/bench.sh "
            "(it writes the same folder) for those.")
        return f"From {how}, {len(names)} cases.{tail}"

    def choose_table(self, data: dict):
        """choose.json: per scene and target error, the cheapest configuration overall and the
        cheapest of Xia's model, with its CPU time per period and its error."""
        d = self.doc
        if data.get("error") or data.get("time"):
            d.para(f"Error: {data.get('error', '?')}. Time: {data.get('time', '?')}.")
        scenes = data.get("scenes") if isinstance(data.get("scenes"), dict) else {}
        for scene, rows_in in scenes.items():
            d.heading(4, f"scene {scene}", anchor=f"choose-{slug(scene)}", toc=False)
            rows = []
            for i, r in enumerate(rows_in if isinstance(rows_in, list) else []):
                if not isinstance(r, dict):
                    continue
                p = lambda *k: f"choose#{pointer('scenes', scene, i, *k)}"
                row = [Cell(r.get("target"), p("target"), key="target")]
                for which in ("any", "xia"):
                    c = r.get(which)
                    if not isinstance(c, dict):
                        row += [Cell(text="none reaches it"), Cell(text=""), Cell(text="")]
                        continue
                    row += [Cell(c.get("name"), p(which, "name"), key="name"),
                            Cell(c.get("cpu_per_period_s"), p(which, "cpu_per_period_s"), key="cpu"),
                            Cell(c.get("error"), p(which, "error"), key="error")]
                rows.append(row)
            d.table(["target error", "cheapest configuration", "CPU s / period", "its error",
                     "cheapest of Xia's model", "CPU s / period", "its error"], rows,
                    attrs={"data-table": "choose", "data-scene": scene})

    def benchmark_tables(self, data: dict):
        d = self.doc
        ctx = data.get("context")
        if isinstance(ctx, dict):
            simple = {k: v for k, v in ctx.items() if not isinstance(v, (dict, list))}
            d.heading(3, "Benchmark context", anchor="bench-context", toc=False)
            d.table(["key", "value"], [[Cell(text=k), Cell(v, f"bench#{pointer('context', k)}", key=k)]
                                       for k, v in simple.items()],
                    attrs={"data-table": "bench-context"})
        bms = data.get("benchmarks")
        if not isinstance(bms, list):
            return
        items = [(i, b) for i, b in enumerate(bms) if isinstance(b, dict)]
        aggs = [(i, b) for i, b in items if b.get("run_type") == "aggregate"]
        chosen, note = items, "every run"
        if aggs:
            for want in ("min", "median", "mean"):
                sel = [(i, b) for i, b in aggs if b.get("aggregate_name") == want]
                if sel:
                    chosen, note = sel, f"the '{want}' aggregate over repetitions"
                    break
        hidden = {"family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
                  "repetition_index", "threads", "aggregate_name", "aggregate_unit", "name"}
        cols: list[str] = []
        for _, b in chosen:
            for k in b:
                if k not in hidden and k not in cols:
                    cols.append(k)
        first = [c for c in ("cpu_time", "real_time", "time_unit", "iterations") if c in cols]
        cols = first + [c for c in cols if c not in first]
        # group by scene
        groups: dict[str, list] = {}
        for i, b in chosen:
            # run_name: the case without an aggregate suffix such as "_min"
            name = str(b.get("run_name", b.get("name", "")))
            m = re.search(r"(?:^|/)scene:([^/]+)", name)
            groups.setdefault(m.group(1) if m else "", []).append((i, b))
        d.heading(3, "Measurements", anchor="bench-measurements", toc=False)
        d.para(f"From benchmark.json ({len(chosen)} cases, {note}); times as Google Benchmark reports "
               f"them, counters as the benchmarks define them.")
        for scene, rows_in in groups.items():
            if scene:
                d.heading(4, f"scene {scene}", anchor=f"bench-scene-{slug(scene)}", toc=False)
            rows = []
            for i, b in rows_in:
                row = [Cell(b.get("name"), f"bench#{pointer('benchmarks', i, 'name')}", key="name")]
                for k in cols:
                    if k in b and not isinstance(b[k], (dict, list)):
                        row.append(Cell(b[k], f"bench#{pointer('benchmarks', i, k)}", key=k))
                    else:
                        row.append(Cell(text=""))
                rows.append(row)
            d.table(["name"] + cols, rows, attrs={"data-table": "bench", "data-scene": scene})

    def stress(self):
        p = self.build / "stress" / "stress.json"
        if not p.is_file():
            return
        self.doc.heading(2, "Stress table", anchor="stress")
        try:
            data = self.load_json(p)
        except ValueError as e:
            self.warn(f"{p}: not valid JSON: {e}")
            return
        if isinstance(data, dict) and "figures" in data:
            self.figure_block(data.get("figures"), p.parent, "stress", "stress")
            data = {k: v for k, v in data.items() if k != "figures"}
        self.generic(data, "stress", "", None)

    def errata(self):
        d = self.doc
        d.heading(2, "Errata and ambiguities of the paper", anchor="errata")
        path = HERE / "errata.json"
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as e:
            self.warn(f"{path}: {e}")
            return
        d.para("The readings of the paper, numbered as in docs/physics.md §errata 1-11: each in our "
               "words, with the reading the code uses and the test that pins it.")
        rows = []
        for i, it in enumerate(data.get("items", [])):
            test, file = it.get("test"), it.get("file")
            if test:
                ok = self.test_exists(test, file)
                if not ok:
                    self.warn(f"errata item {it.get('item')}: test {test} not found in {file}")
                th = f"<code>{esc(test)}</code><br><small>{esc(file or '')}</small>"
                tm = f"`{test}` ({file})" if file else f"`{test}`"
                if not ok:
                    th += ' <span class="verdict v-bad">test not found</span>'
                    tm += " ❌ test not found"
                tcell = Cell(html_text=th, md=tm, key="test")
            else:
                tcell = Cell(html_text='<span class="verdict v-doc">not yet pinned</span>',
                             md="⚠️ not yet pinned", key="test")
            rows.append([Cell(it.get("item"), f"errata#{pointer('items', i, 'item')}", key="item"),
                         Cell(it.get("where"), f"errata#{pointer('items', i, 'where')}", key="where"),
                         Cell(html_text=f"<strong>{esc(it.get('title', ''))}</strong><br>{esc(it.get('paper', ''))}",
                              md=f"**{md_esc(it.get('title', ''))}** {md_esc(it.get('paper', ''))}"),
                         Cell(it.get("ours"), f"errata#{pointer('items', i, 'ours')}", key="ours"),
                         tcell])
        d.table(["#", "where", "the paper", "our reading", "pinned by"], rows,
                attrs={"data-table": "errata"})

    def test_exists(self, test: str, file: str | None) -> bool:
        if "." not in test:
            return False
        suite, name = test.split(".", 1)
        files = [self.source / file] if file else list((self.source / "tests").rglob("*.cpp"))
        pat = re.compile(r"\bTEST(?:_F|_P)?\s*\(\s*" + re.escape(suite) + r"\s*,\s*" + re.escape(name) + r"\s*\)")
        for p in files:
            try:
                if pat.search(p.read_text(encoding="utf-8", errors="replace")):
                    return True
            except OSError:
                pass
        return False

    def appendix(self):
        d = self.doc
        d.heading(2, "Appendix: how this was built", anchor="appendix")
        info = environment(self.build, self.source)
        for part, title, header in (("compiler", "Compiler and flags", ["key", "value"]),
                                    ("packages", "Library versions (Debian packages)",
                                     ["package", "version"]),
                                    ("machine", "Machine", ["key", "value"]),
                                    ("revision", "Revision and date", ["key", "value"])):
            d.heading(3, title, anchor=f"appendix-{part}", toc=False)
            d.table(header, [[Cell(text=k), Cell(text=v)] for k, v in info[part]],
                    attrs={"data-table": f"appendix-{part}"})
        d.heading(3, "How to rerun", anchor="appendix-rerun", toc=False)
        d.para("From the repository root (Debian 12, as root), as in the README:")
        d.code("./scripts/main.sh    # install missing packages, build, run every reproduction, write this report\n"
               "./scripts/test.sh    # the same install and build, then ctest\n"
               "ctest --test-dir build -L reproduction    # the reproductions only\n"
               "ctest --test-dir build -L benchmark       # the benchmark smoke run\n"
               "python3 report/make_report.py --build build --out report/generated    # this report")
        cmds = [str(f["command"]) for f in self.figures if f.get("command")]
        if cmds:
            d.para("One figure at a time:")
            d.code("\n".join(cmds))

    # ---- the whole

    def write(self):
        names = self.load_figures()
        d = self.doc
        now = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        rev = git_revision(self.source)
        d.raw(f'<h1 id="top">coulomb2d — reproduction report</h1>',
              "# coulomb2d — reproduction report\n")
        d.para(f"F. Xia, Modelling of a two-dimensional Coulomb friction oscillator: which of the paper's "
               f"numbers hold, how accurate each way of simulating it is, and what each accuracy costs. "
               f"Written {now} from {len(names)} reproduction(s) at revision {rev}.", cls="lead")
        toc_at = len(d.h), len(d.m)
        self.summary()
        for f in self.figures:
            self.figure_section(f)
        if not any(f["_name"] == DENHARTOG for f in self.figures):
            d.heading(2, "Den Hartog chart and agreement", anchor="fig-denhartog")
            d.para("No denhartog/results.json yet: the Den Hartog reproduction has not run.")
        self.benchmarks()
        self.stress()
        self.errata()
        self.appendix()
        # problems and table of contents go to the top
        top_h, top_m = [], []
        if self.problems:
            top_h.append('<div class="problems"><strong>Problems found while writing this report:</strong><ul>'
                         + "".join(f"<li>{esc(p)}</li>" for p in self.problems) + "</ul></div>")
            top_m.append("**Problems found while writing this report:**\n\n"
                         + "\n".join(f"* {md_esc(p)}" for p in self.problems) + "\n")
        toc_h = ['<nav class="toc"><strong>Contents</strong><ul>']
        toc_m = ["**Contents**\n"]
        for level, text, anchor in d.toc:
            if level == 2:
                toc_h.append(f'<li><a href="#{esc(anchor)}">{esc(text)}</a></li>')
                toc_m.append(f"* [{md_esc(text)}](#{anchor})")
        toc_h.append("</ul></nav>")
        top_h += ["".join(toc_h)]
        top_m += ["\n".join(toc_m) + "\n"]
        d.h[toc_at[0]:toc_at[0]] = top_h
        d.m[toc_at[1]:toc_at[1]] = top_m
        page = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
                "<meta name=\"generator\" content=\"report/make_report.py\">"
                "<title>coulomb2d — reproduction report</title>"
                f"<style>{STYLE}</style></head>\n<body><main>\n" + "\n".join(d.h)
                + "\n</main></body></html>\n")
        # Paths (and any text) may hold bytes that are not UTF-8 (a Latin-1 folder name): written
        # as U+FFFD, one per byte, as the C++ outputs do; main() lists it among the problems.
        # The marker that lists the files is written by safe_output.StagedFolder.commit().
        (self.out / "index.html").write_text(utf8_text(page), encoding="utf-8")
        (self.out / "README.md").write_text(utf8_text("\n".join(d.m)), encoding="utf-8")


def utf8_clean(s: str) -> bool:
    """True when s can be written as UTF-8 (no lone surrogates from undecodable bytes)."""
    try:
        s.encode("utf-8")
        return True
    except UnicodeEncodeError:
        return False


def utf8_text(s) -> str:
    """s with every lone surrogate (an undecodable byte of a path, or a JSON \\udcxx) as U+FFFD."""
    s = str(s)
    if utf8_clean(s):
        return s
    return "".join("\ufffd" if "\ud800" <= ch <= "\udfff" else ch for ch in s)


def pointer_join(ptr: str, *parts) -> str:
    return ptr + pointer(*parts)


# --------------------------------------------------------------------------------------------
# a small Markdown to HTML converter for bench/choose.md (headings, tables, lists, code, text)


def _inline(s: str) -> str:
    s = esc(s)
    s = re.sub(r"`([^`]+)`", r"<code>\1</code>", s)
    s = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", s)
    s = re.sub(r"(?<!\*)\*([^*\s][^*]*)\*(?!\*)", r"<em>\1</em>", s)
    s = re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)",
               lambda m: f'<a href="{m.group(2)}">{m.group(1)}</a>'
               if not re.match(r"(?i)javascript:", m.group(2)) else m.group(1), s)
    return s


def markdown_to_html(text: str) -> str:
    out: list[str] = []
    lines = text.replace("\r", "").split("\n")
    i = 0
    para: list[str] = []

    def flush():
        if para:
            out.append("<p>" + _inline(" ".join(para)) + "</p>")
            para.clear()

    def cells(line):
        line = line.strip()
        if line.startswith("|"):
            line = line[1:]
        if line.endswith("|") and not line.endswith("\\|"):
            line = line[:-1]
        return [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)]

    while i < len(lines):
        line = lines[i]
        st = line.strip()
        if st.startswith("```"):
            flush()
            j = i + 1
            block = []
            while j < len(lines) and not lines[j].strip().startswith("```"):
                block.append(lines[j])
                j += 1
            out.append("<pre><code>" + esc("\n".join(block)) + "</code></pre>")
            i = j + 1
            continue
        m = re.match(r"(#{1,6})\s+(.*)", st)
        if m:
            flush()
            level = min(len(m.group(1)) + 2, 6)
            out.append(f"<h{level}>{_inline(m.group(2))}</h{level}>")
            i += 1
            continue
        if st.startswith("|") and i + 1 < len(lines) and re.match(r"^\s*\|?\s*:?-{2,}", lines[i + 1]):
            flush()
            head = cells(st)
            i += 2
            body = []
            while i < len(lines) and lines[i].strip().startswith("|"):
                body.append(cells(lines[i]))
                i += 1
            t = ['<div class="scroll"><table data-table="markdown"><thead><tr>']
            t += [f"<th>{_inline(c)}</th>" for c in head]
            t.append("</tr></thead><tbody>")
            for r in body:
                t.append("<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>")
            t.append("</tbody></table></div>")
            out.append("".join(t))
            continue
        if re.match(r"^[-*]\s+", st):
            flush()
            items = []
            while i < len(lines) and re.match(r"^\s*[-*]\s+", lines[i]):
                items.append(re.sub(r"^\s*[-*]\s+", "", lines[i]))
                i += 1
            out.append("<ul>" + "".join(f"<li>{_inline(x)}</li>" for x in items) + "</ul>")
            continue
        if not st:
            flush()
        else:
            para.append(st)
        i += 1
    flush()
    return "\n".join(out)


# --------------------------------------------------------------------------------------------
# the environment: compiler, packages, machine, revision


def run(cmd: list[str], cwd: Path | None = None) -> str | None:
    try:
        r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=20)
    except (OSError, subprocess.SubprocessError):
        return None
    return r.stdout.strip() if r.returncode == 0 else None


def git_revision(source: Path) -> str:
    head = run(["git", "rev-parse", "HEAD"], source)
    if not head:
        return "unknown (not a git checkout)"
    status = run(["git", "status", "--porcelain", "--untracked-files=no"], source)
    return head + (" (dirty: uncommitted changes)" if status else " (clean)")


def environment(build: Path, source: Path) -> dict:
    cache = {}
    try:
        for line in (build / "CMakeCache.txt").read_text(errors="replace").splitlines():
            m = re.match(r"^([A-Za-z0-9_]+):[A-Z_]+=(.*)$", line)
            if m:
                cache[m.group(1)] = m.group(2)
    except OSError:
        pass
    cxx = cache.get("CMAKE_CXX_COMPILER") or "c++"
    version = run([cxx, "--version"]) or run(["c++", "--version"]) or "unknown"
    bt = cache.get("CMAKE_BUILD_TYPE", "")
    compiler = [
        ("CMAKE_CXX_COMPILER", cache.get("CMAKE_CXX_COMPILER", "(no CMakeCache.txt)")),
        ("compiler version", version.splitlines()[0] if version else "unknown"),
        ("CMAKE_BUILD_TYPE", bt),
        ("CMAKE_CXX_FLAGS", cache.get("CMAKE_CXX_FLAGS", "")),
    ]
    if bt:
        compiler.append((f"CMAKE_CXX_FLAGS_{bt.upper()}", cache.get(f"CMAKE_CXX_FLAGS_{bt.upper()}", "")))
    for k in ("CMAKE_CXX_STANDARD", "COULOMB2D_WERROR", "CMAKE_GENERATOR", "CMAKE_COMMAND"):
        if k in cache:
            compiler.append((k, cache[k]))
    compiler.append(("build folder", str(build)))
    packages = []
    try:
        names = [l.split("#")[0].strip() for l in (source / "scripts" / "debian-packages.txt").read_text().splitlines()]
        names = [n for n in names if n]
    except OSError:
        names = []
    if names:
        out = run(["dpkg-query", "-W", "-f=${Package}\t${Version}\n"] + names)
        got = {}
        if out is None:
            # dpkg-query fails when one package is unknown: ask one at a time
            for n in names:
                o = run(["dpkg-query", "-W", "-f=${Package}\t${Version}\n", n])
                got[n] = o.split("\t", 1)[1] if o and "\t" in o else "not installed"
        else:
            for l in out.splitlines():
                if "\t" in l:
                    k, v = l.split("\t", 1)
                    got[k] = v or "not installed"
        packages = [(n, got.get(n, "not installed")) for n in names]
    model = "unknown"
    try:
        for l in Path("/proc/cpuinfo").read_text().splitlines():
            if l.startswith("model name"):
                model = l.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = "unknown"
    try:
        for l in Path("/proc/meminfo").read_text().splitlines():
            if l.startswith("MemTotal"):
                kb = int(l.split()[1])
                mem = f"{kb / 1024 / 1024:.1f} GiB"
                break
    except (OSError, ValueError):
        pass
    machine = [("uname -a", run(["uname", "-a"]) or " ".join(platform.uname())), ("processors (nproc)", str(os.cpu_count())),
               ("CPU model", model), ("memory", mem), ("Python", platform.python_version())]
    revision = [("git revision", git_revision(source)),
                ("date", _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC"))]
    return {"compiler": compiler, "packages": packages, "machine": machine, "revision": revision}


# --------------------------------------------------------------------------------------------


def check_build(given: Path) -> Path:
    """The build folder, resolved; SystemExit with a message when it is not one."""
    build = Path(os.path.abspath(given))
    if not build.is_dir():
        raise SystemExit(f"make_report: error: --build {given}: not a folder (give the CMake build "
                         f"folder, e.g. build)")
    if not (build / "CMakeCache.txt").is_file() and not (build / "reproductions").is_dir():
        raise SystemExit(f"make_report: error: --build {given}: not a build folder (it has neither "
                         f"CMakeCache.txt nor reproductions/)")
    return build


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", required=True, type=Path, help="the CMake build folder")
    ap.add_argument("--out", required=True, type=Path,
                    help="the report folder to write (replaced whole: docs/outputs.md)")
    ap.add_argument("--source", type=Path, default=SOURCE_ROOT, help="the source tree (default: this checkout)")
    ap.add_argument("--strict", action="store_true",
                    help="exit 1 when any problem was found (a missing image or scene, a missing or "
                         "partial reproduction, ...)")
    a = ap.parse_args(argv)
    # Everything that can be checked before the work is checked first: the old report stays until
    # the new one is complete (safe_output.py).
    try:
        build = check_build(a.build)
        out = safe_output.check_destination(a.out, MARKER)
    except SystemExit as e:
        print(e, file=sys.stderr)
        return 1
    except safe_output.DestinationError as e:
        print(f"make_report: error: {e}", file=sys.stderr)
        return 1
    try:
        with safe_output.StagedFolder(out, MARKER) as stage:
            r = Report(build, stage.path, a.source.resolve())
            for what, p in (("--build", build), ("--out", out)):
                if not utf8_clean(str(p)):
                    r.warn(f"{what} holds bytes that are not UTF-8: they are shown as U+FFFD")
            try:
                r.write()
            except SystemExit as e:
                print(e, file=sys.stderr)
                return 1
            stage.commit()
    except safe_output.DestinationError as e:
        print(f"make_report: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"make_report: error: cannot write the report {a.out}: {e.strerror or e} "
              f"({e.filename or ''}); the earlier report, if any, is kept", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("make_report: interrupted; the earlier report, if any, is kept", file=sys.stderr)
        return 130
    n = len(r.figures)
    print(f"make_report: wrote {utf8_text(out)}/index.html and README.md ({n} reproduction(s), "
          f"{len(r.problems)} problem(s))")
    return 1 if (a.strict and r.problems) else 0


if __name__ == "__main__":
    sys.exit(main())
