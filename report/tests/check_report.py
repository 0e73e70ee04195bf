#!/usr/bin/env python3
"""Check a report written by report/make_report.py against the build folder it was written from.

    python3 report/tests/check_report.py --report DIR --build BUILD [--errata report/errata.json]

Checks, independently of the generator's code:
* index.html parses (html.parser) with balanced tags: every non-void element closed, in order;
  no external stylesheet, script, font or image (viewable offline);
* every image the page references (img src, and links to .png/.svg) is a relative path to a file
  in the report folder that is a valid PNG (signature, IHDR with a good CRC, IEND) or SVG (XML
  with an <svg> root);
* every image a results.json names is in the page, byte for byte;
* every table cell that carries data-src="<source>#<JSON pointer>" holds exactly the value at
  that pointer: data-value decodes to the same JSON value (type and bits), the title holds its
  full form, and the text shown is its full form or, for a float, its %.6g form;
* every check of every results.json is a row of that figure's checks table with all its values,
  every claim is in the figure's claims table and in the summary table, ahead of the checks
  table; each claim's verdict is what the checks it names give (recomputed here); every
  regression pin is in the figure's pins table;
* no image is shown twice; the text cites no file outside the repository (no path that climbs out of
  it, no upper-case notes file but the repository's README.md and CHANGELOG.md);
* the Markdown twin README.md references the same set of images and shows every check's name and
  full value; the errata table has a row per errata item, marked "not yet pinned" when no test.
Prints one line per problem; exit code 1 when there is any.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlparse

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pngtools  # noqa: E402

VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "param",
        "source", "track", "wbr"}


class Page(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.errors: list[str] = []
        self.stack: list[tuple[str, int]] = []
        self.images: list[str] = []  # img src
        self.links: list[str] = []   # a href
        self.external: list[str] = []
        self.cells: list[dict] = []  # data-src cells with their table
        self.tables: list[dict] = []
        self.rows: list[dict] = []
        self.sections: set[str] = set()
        self._cell = None
        self._table = None
        self._row = None
        self.text_chunks: list[str] = []
        self.doctype = False

    def handle_decl(self, decl):
        if decl.lower().startswith("doctype"):
            self.doctype = True

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        line = self.getpos()[0]
        if tag not in VOID:
            self.stack.append((tag, line))
        self._attrs(tag, a)

    def handle_startendtag(self, tag, attrs):
        if tag not in VOID:
            self.errors.append(f"line {self.getpos()[0]}: <{tag}/> is not a void element")
        self._attrs(tag, dict(attrs))

    def _attrs(self, tag, a):
        if tag == "img":
            self.images.append(a.get("src") or "")
        elif tag == "a" and a.get("href"):
            self.links.append(a["href"])
        elif tag == "link" and "stylesheet" in (a.get("rel") or "").lower():
            self.external.append(f"<link rel=stylesheet href={a.get('href')}>")
        elif tag == "link" and "preload" in (a.get("rel") or "").lower():
            self.external.append(f"<link rel=preload href={a.get('href')}>")
        elif tag == "script" and a.get("src"):
            self.external.append(f"<script src={a['src']}>")
        elif tag in ("iframe", "object", "embed", "video", "audio", "source"):
            self.external.append(f"<{tag}>")
        if "style" in a and re.search(r"url\(", a["style"] or ""):
            self.external.append(f"inline style with url(): {a['style']}")
        if tag == "table":
            self._table = {"attrs": a, "rows": 0, "cells": []}
            self.tables.append(self._table)
        if tag == "section" and a.get("data-figure"):
            self.sections.add(a["data-figure"])
        if tag == "tr" and self._table is not None:
            self._row = {"attrs": a, "table": self._table, "cells": []}
            if "data-check" in a or "data-claim" in a:
                self.rows.append(self._row)
            self._table["rows"] += 1 if tag == "tr" and a.get("data-check") is not None else 0
        if tag in ("td", "th"):
            self._cell = {"attrs": a, "text": "", "table": self._table, "row": self._row}
            if self._row is not None:
                self._row["cells"].append(self._cell)

    def handle_endtag(self, tag):
        line = self.getpos()[0]
        if tag in VOID:
            return
        if not self.stack:
            self.errors.append(f"line {line}: </{tag}> closes nothing")
            return
        top, opened = self.stack[-1]
        if top != tag:
            self.errors.append(f"line {line}: </{tag}> closes <{top}> opened on line {opened}")
            # recover: pop to the matching tag if there is one
            for i in range(len(self.stack) - 1, -1, -1):
                if self.stack[i][0] == tag:
                    del self.stack[i:]
                    break
            return
        self.stack.pop()
        if tag in ("td", "th") and self._cell is not None:
            c = self._cell
            if "data-src" in c["attrs"]:
                self.cells.append(c)
                if c["table"] is not None:
                    c["table"]["cells"].append(c)
            self._cell = None
        if tag == "table":
            self._table = None
        if tag == "tr":
            self._row = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell["text"] += data
        self.text_chunks.append(data)

    def close(self):
        super().close()
        for tag, line in self.stack:
            self.errors.append(f"<{tag}> opened on line {line} is never closed")


# ---- values


def full_form(v) -> str:
    # Written again on purpose, not imported from make_report.py: a formatting bug in the
    # generator must not be shared by the check that guards it.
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


def same(a, b) -> bool:
    """Exact equality of JSON values: types (bool, int, float, str) and float bits."""
    if type(a) is not type(b):
        return False
    if isinstance(a, float):
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        return a == b and math.copysign(1, a) == math.copysign(1, b)
    if isinstance(a, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    return a == b


def resolve(doc, ptr: str):
    if ptr == "":
        return doc
    if not ptr.startswith("/"):
        raise KeyError(ptr)
    cur = doc
    for part in ptr[1:].split("/"):
        part = part.replace("~1", "/").replace("~0", "~")
        if isinstance(cur, list):
            cur = cur[int(part)]
        elif isinstance(cur, dict):
            cur = cur[part]
        else:
            raise KeyError(part)
    return cur


def load_json(path: Path):
    text = path.read_text(encoding="utf-8")
    text = re.sub(r"(?<![\w\"])-NaN\b", "NaN", text)
    return json.loads(text)


# ---- images


def image_problem(path: Path) -> str | None:
    try:
        data = path.read_bytes()
    except OSError as e:
        return f"cannot read: {e}"
    suffix = path.suffix.lower()
    if suffix == ".png":
        return pngtools.header_problem(data)
    if suffix == ".svg":
        try:
            root = ET.fromstring(data)
        except ET.ParseError as e:
            return f"not XML: {e}"
        if root.tag.rsplit("}", 1)[-1] != "svg":
            return f"root element is <{root.tag}>, not <svg>"
        return None
    return f"not a PNG or SVG file name ({suffix})"


def local_target(report: Path, ref: str, what: str, errors: list[str]) -> Path | None:
    u = urlparse(ref)
    if u.scheme or u.netloc or ref.startswith("/"):
        errors.append(f"{what}: '{ref}' is not a relative link (the report must be self-contained)")
        return None
    p = (report / unquote(u.path)).resolve()
    try:
        p.relative_to(report.resolve())
    except ValueError:
        errors.append(f"{what}: '{ref}' points outside the report folder")
        return None
    return p


# ---- the check


def check_report(report: Path, build: Path, errata: Path | None = None) -> list[str]:
    errors: list[str] = []
    html_path, md_path = report / "index.html", report / "README.md"
    if not html_path.is_file():
        return [f"{html_path}: missing"]
    if not md_path.is_file():
        errors.append(f"{md_path}: missing")
    page = Page()
    page.feed(html_path.read_text(encoding="utf-8"))
    page.close()
    errors += [f"index.html: {e}" for e in page.errors]
    if not page.doctype:
        errors.append("index.html: no <!DOCTYPE html>")
    errors += [f"index.html: external resource {e}" for e in page.external]

    # images the page references
    refs = [("img", s) for s in page.images]
    refs += [("a", h) for h in page.links if urlparse(h).path.lower().endswith((".png", ".svg"))]
    html_images: set[str] = set()
    referenced_bytes: set[bytes] = set()
    for kind, ref in refs:
        if kind == "img" and not ref:
            errors.append("index.html: <img> without src")
            continue
        p = local_target(report, ref, f"index.html <{kind}>", errors)
        if p is None:
            continue
        html_images.add(ref)
        if not p.is_file():
            errors.append(f"index.html: image '{ref}' does not exist")
            continue
        prob = image_problem(p)
        if prob:
            errors.append(f"index.html: image '{ref}' is not a valid image: {prob}")
        referenced_bytes.add(p.read_bytes())
    # other local links must exist too (scene files, anchors aside)
    for h in page.links:
        u = urlparse(h)
        if u.scheme or u.netloc or not u.path:
            continue
        p = local_target(report, h, "index.html <a>", errors)
        if p is not None and not p.exists():
            errors.append(f"index.html: link '{h}' points to a missing file")

    # the sources
    figures: dict[str, dict] = {}
    for rj in sorted((build / "reproductions").glob("*/results.json")):
        try:
            figures[rj.parent.name] = load_json(rj)
        except ValueError as e:
            errors.append(f"{rj}: not JSON: {e}")
    sources: dict[str, object] = dict(figures)
    for name, path in (("bench", build / "bench" / "benchmark.json"), ("stress", build / "stress" / "stress.json"),
                       ("choose", build / "bench" / "choose.json")):
        if path.is_file():
            sources[name] = load_json(path)
    errata = errata or Path(__file__).resolve().parent.parent / "errata.json"
    if errata.is_file():
        sources["errata"] = load_json(errata)

    # every data-src cell holds its source's value
    seen_src: dict[str, dict] = {}
    for c in page.cells:
        a = c["attrs"]
        src = a.get("data-src") or ""
        name, _, ptr = src.partition("#")
        seen_src.setdefault(src, c)
        if name not in sources:
            errors.append(f"cell {src}: unknown source '{name}'")
            continue
        try:
            want = resolve(sources[name], ptr)
        except (KeyError, IndexError, ValueError):
            errors.append(f"cell {src}: no such value in the source")
            continue
        try:
            got = json.loads(a.get("data-value", ""))
        except ValueError:
            errors.append(f"cell {src}: data-value {a.get('data-value')!r} is not JSON")
            continue
        if not same(got, want):
            errors.append(f"cell {src}: data-value {full_form(got)} but the source has {full_form(want)}")
        text = c["text"].strip()
        full = full_form(want)
        shown_ok = text == full.strip() or (want is None and text == "—")
        if not shown_ok and isinstance(want, float) and math.isfinite(want) and text == "%.6g" % want:
            shown_ok = True
            if a.get("title") != full:
                errors.append(f"cell {src}: shows {text} but its title {a.get('title')!r} is not the full value {full}")
        if not shown_ok:
            errors.append(f"cell {src}: shows {text!r} but the source has {full}")

    def cells_in(table_kind: str, fig: str | None):
        out = {}
        for t in page.tables:
            if t["attrs"].get("data-table") == table_kind and (fig is None or t["attrs"].get("data-figure") == fig):
                for c in t["cells"]:
                    out[c["attrs"]["data-src"]] = c
        return out

    md = md_path.read_text(encoding="utf-8") if md_path.is_file() else ""
    md_lines = md.splitlines()
    for fn, data in figures.items():
        if not isinstance(data, dict) or "checks" not in data or "figure" not in data:
            errors.append(f"{fn}/results.json: required key 'figure' or 'checks' missing")
            continue
        if fn not in page.sections:
            errors.append(f"{fn}: no section in the page")
        # checks
        tables = [t for t in page.tables if t["attrs"].get("data-table") == "checks"
                  and t["attrs"].get("data-figure") == fn]
        checks = data["checks"]
        if checks and len(tables) != 1:
            errors.append(f"{fn}: expected one checks table, found {len(tables)}")
        nrows = sum(t["rows"] for t in tables)
        if checks and nrows != len(checks):
            errors.append(f"{fn}: the checks table has {nrows} rows, results.json {len(checks)} checks")
        cells = cells_in("checks", fn)
        for i, chk in enumerate(checks):
            for k, v in chk.items():
                src = f"{fn}#/checks/{i}/{k.replace('~', '~0').replace('/', '~1')}"
                if src not in cells:
                    errors.append(f"{fn}: check {i} ({chk.get('name')}): '{k}' is not in the checks table")
            # the Markdown twin: a table row with the name and the full value
            name = str(chk.get("name", ""))
            mdv = md_cell(full_form(chk.get("value"))) if "value" in chk else ""
            if not any(md_cell(name) in ln and mdv in ln for ln in md_lines if ln.startswith("|")):
                errors.append(f"README.md: no checks row for {fn} '{name}' with value {mdv}")
        # claims
        claims = data.get("claims") or []
        cells = cells_in("claims", fn)
        summ = cells_in("summary-claims", None)
        for i, cl in enumerate(claims if isinstance(claims, list) else []):
            if not isinstance(cl, dict):
                continue
            for k in ("claim", "paper", "ours", "verdict", "explanation"):
                if k in cl and f"{fn}#/claims/{i}/{k}" not in cells:
                    errors.append(f"{fn}: claim {i}: '{k}' is not in the claims table")
            if "verdict" in cl and f"{fn}#/claims/{i}/verdict" not in summ:
                errors.append(f"{fn}: claim {i} is not in the summary table")
        # images named by results.json are in the page
        named = []
        for e in (data.get("figures") or []) + ((data.get("convergence") or {}).get("figures") or []
                                                 if isinstance(data.get("convergence"), dict) else []):
            if isinstance(e, dict):
                named += [e[k] for k in ("png", "svg") if isinstance(e.get(k), str)]
        for n in named:
            p = build / "reproductions" / fn / n
            if not p.is_file():
                errors.append(f"{fn}: results.json names '{n}', which does not exist in the build")
            elif p.read_bytes() not in referenced_bytes:
                errors.append(f"{fn}: image '{n}' is not in the page")
    # each image once: a figure shown twice doubles the page for nothing
    counts: dict[str, int] = {}
    for s in page.images:
        counts[s] = counts.get(s, 0) + 1
    for s, n in counts.items():
        if n > 1:
            errors.append(f"index.html: image '{s}' is shown {n} times")
    # the page stands alone: no reference to files outside the repository
    text_all = "".join(page.text_chunks)
    outside = re.compile(
        r"(?<![\w.])\.\./\w[\w./-]*"  # a path that climbs out of the repository
        r"|\b(?!README\.md|CHANGELOG\.md)[A-Z][A-Z_]+\.md\b"  # notes the repository does not hold
    )
    for bad in sorted(set(m.group(0) for m in outside.finditer(text_all))):
        errors.append(f"index.html: the text refers to '{bad}' (cite docs/physics.md §errata N)")
    for fn, data in figures.items():
        if not isinstance(data, dict):
            continue
        # the claims (with their evidence) come before the long tables of the section
        order = [t["attrs"].get("data-table") for t in page.tables
                 if t["attrs"].get("data-figure") == fn]
        if data.get("claims") and "claims" in order and "checks" in order \
                and order.index("claims") > order.index("checks"):
            errors.append(f"{fn}: the checks table comes before the claims table")
        # each claim's verdict follows from the checks it names (recomputed here)
        verdict_of = {c.get("name"): c.get("verdict") for c in data.get("checks", [])
                      if isinstance(c, dict)}
        for i, cl in enumerate(data.get("claims") or []):
            if not isinstance(cl, dict) or "checks" not in cl:
                continue
            names = [e.get("name") if isinstance(e, dict) else e for e in cl["checks"]]
            ok = bool(names) and all(verdict_of.get(n) == "pass" for n in names)
            want = ("reproduced" if cl.get("paper_statement_holds", True) else "documented discrepancy") \
                if ok else "fail"
            if cl.get("verdict") != want:
                errors.append(f"{fn}: claim {i} ({cl.get('claim')}) says '{cl.get('verdict')}' but its "
                              f"checks give '{want}'")
        # the regression pins are in their own table
        pins = data.get("regression_pins") or []
        cells = cells_in("pins", fn)
        for i, p in enumerate(pins if isinstance(pins, list) else []):
            if f"{fn}#/regression_pins/{i}/value" not in cells:
                errors.append(f"{fn}: regression pin {i} ({p.get('name')}) is not in the pins table")

    for sec in page.sections:
        if sec not in figures:
            errors.append(f"the page has a section for '{sec}' but the build has no {sec}/results.json")

    # benchmarks
    if (build / "bench" / "benchmark.json").is_file():
        if not any(c["attrs"]["data-src"].startswith("bench#/benchmarks/") for c in page.cells):
            errors.append("benchmark.json exists but the page has no benchmark table")
    elif not (build / "bench").is_dir() or not any((build / "bench").iterdir()):
        if "benchmarks not run" not in "".join(page.text_chunks).lower():
            errors.append("no benchmark output, and the page does not say 'benchmarks not run'")

    # errata
    if "errata" in sources:
        rows = {}
        for t in page.tables:
            if t["attrs"].get("data-table") == "errata":
                for c in t["cells"]:
                    rows[c["attrs"]["data-src"]] = c
        text = "".join(page.text_chunks)
        for i, it in enumerate(sources["errata"].get("items", [])):
            if f"errata#/items/{i}/item" not in rows:
                errors.append(f"errata item {it.get('item')} is not in the errata table")
        if any(it.get("test") is None for it in sources["errata"].get("items", [])) and "not yet pinned" not in text:
            errors.append("an errata item has no test but the page does not say 'not yet pinned'")

    # the Markdown twin references the same images
    md_images = set(re.findall(r"!\[[^\]]*\]\(([^)\s]+)\)", md))
    md_images |= {m for m in re.findall(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)", md)
                  if urlparse(m).path.lower().endswith((".png", ".svg"))}
    md_images |= set(re.findall(r"<img[^>]*\bsrc=\"([^\"]+)\"", md))
    if md_path.is_file() and md_images != html_images:
        only_h, only_m = sorted(html_images - md_images), sorted(md_images - html_images)
        errors.append(f"README.md and index.html reference different images: only in the HTML {only_h}, "
                      f"only in the Markdown {only_m}")
    for ref in md_images - html_images:
        p = local_target(report, ref, "README.md", errors)
        if p is not None and not p.is_file():
            errors.append(f"README.md: image '{ref}' does not exist")
    return errors


def md_cell(s: str) -> str:
    s = str(s).replace("\r", "")
    return s.replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ").replace("<", "&lt;").replace(">", "&gt;")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="check a generated report")
    ap.add_argument("--report", required=True, type=Path)
    ap.add_argument("--build", required=True, type=Path)
    ap.add_argument("--errata", type=Path)
    a = ap.parse_args(argv)
    errors = check_report(a.report, a.build, a.errata)
    for e in errors:
        print(f"check_report: {e}")
    if errors:
        print(f"check_report: {len(errors)} problem(s) in {a.report}")
        return 1
    print(f"check_report: {a.report} is consistent with {a.build}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
