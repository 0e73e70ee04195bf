#!/usr/bin/env python3
"""ctest report_check: write the report from the fixture build folder and check it; then break
the report (or its inputs) in each way the checker must notice, and expect it to notice.

    python3 report/tests/report_check.py [--workdir DIR]
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import check_report  # noqa: E402

MAKE = HERE.parent / "make_report.py"
FIXTURE = HERE / "fixture"

failures: list[str] = []


def make(build: Path, out: Path, *extra) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(MAKE), "--build", str(build), "--out", str(out), *extra],
                          capture_output=True, text=True)


def expect(cond: bool, what: str, detail: str = ""):
    print(("ok   " if cond else "FAIL ") + what + (f"\n     {detail}" if detail and not cond else ""))
    if not cond:
        failures.append(what)


def expect_errors(report: Path, build: Path, what: str, pattern: str):
    errs = check_report.check_report(report, build)
    hit = [e for e in errs if re.search(pattern, e)]
    expect(bool(hit), f"negative: {what} is noticed",
           f"expected a problem matching {pattern!r}; got {errs or 'none'}")


def edit(path: Path, old: str, new: str, count: int = 1):
    s = path.read_text(encoding="utf-8")
    if old not in s:
        raise AssertionError(f"{path}: {old!r} not found (the test is out of date)")
    path.write_text(s.replace(old, new, count), encoding="utf-8")


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--workdir", type=Path)
    a = ap.parse_args()
    work = a.workdir or Path(tempfile.mkdtemp(prefix="report_check-"))
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    build = work / "build"
    shutil.copytree(FIXTURE, build)
    out = work / "report"

    # ---- the fixture: written and consistent
    r = make(build, out, "--strict")
    expect(r.returncode == 0, "make_report --strict on the fixture exits 0", r.stderr)
    if r.returncode != 0:
        return 1
    errs = check_report.check_report(out, build)
    expect(not errs, "the fixture report passes every check", "\n     ".join(errs))
    html = (out / "index.html").read_text(encoding="utf-8")
    md = (out / "README.md").read_text(encoding="utf-8")
    fig6 = json.loads((build / "reproductions/fig6/results.json").read_text())
    expect("not yet pinned" in html and "not yet pinned" in md, "errata without a test say 'not yet pinned'")
    expect('title="0.30000000000000004"' in html, "a long float shows its full value in the title")
    expect("0.30000000000000004" in md, "the Markdown twin prints full values")
    expect(all(f"fig-{n}" in html for n in ("fig3", "fig6", "denhartog", "beyond_timeseries")),
           "every results.json has a section, beyond_timeseries included")
    expect(html.index('id="summary"') < html.index('id="fig-fig3"') < html.index('id="fig-fig3-full"')
           < html.index('id="fig-fig6"')
           < html.index('id="fig-beyond_timeseries"') < html.index('id="fig-denhartog"')
           < html.index('id="benchmarks"') < html.index('id="errata"') < html.index('id="appendix"'),
           "sections in order: summary, figures (a full study after its figure), Den Hartog, benchmarks, "
           "errata, appendix")
    expect("warning" not in r.stderr, "no warnings on the fixture", r.stderr)
    expect(html.count('data-table="summary-claims"') == 1 and
           len(re.findall(r'<tr data-figure="fig6" data-claim', html)) == len(fig6["claims"]),
           "the summary table lists every claim")
    expect("v-ok" in html and "v-bad" in html and "v-doc" in html, "verdict colour classes are used")
    expect("http://" not in html.replace("http://www.w3.org", "") and "https://" not in html,
           "no external URL in the page")
    expect("-NaN" not in html and 'data-src="bench#/benchmarks/1/neg_nan"' in html,
           "Google Benchmark's -NaN is read")
    expect("CMAKE_CXX_FLAGS_RELEASE" in html and "-O3 -DNDEBUG" in html, "the appendix reads CMakeCache.txt")
    expect((out / "fig6/scenes/fig6.toml").is_file() and 'href="fig6/scenes/fig6.toml"' in html,
           "the scene file is copied and linked")
    again = make(build, out)
    expect(again.returncode == 0, "writing over a previous report works", again.stderr)

    def fresh(name: str) -> Path:
        d = work / name
        shutil.copytree(out, d)
        return d

    # ---- negative cases: the checker must notice each
    d = fresh("corrupt-png")
    p = d / "fig6/fig6.png"
    p.write_bytes(b"\x89PNX" + p.read_bytes()[4:])
    expect_errors(d, build, "a PNG with a broken signature", r"fig6/fig6\.png.*not a valid image")

    d = fresh("truncated-png")
    p = d / "fig6/convergence/alpha.png"
    p.write_bytes(p.read_bytes()[:-20])
    expect_errors(d, build, "a truncated PNG", r"alpha\.png.*(IEND|not in the page)")

    d = fresh("bad-ihdr-crc")
    p = d / "denhartog/chart.png"
    b = bytearray(p.read_bytes())
    b[20] ^= 0xFF
    p.write_bytes(bytes(b))
    expect_errors(d, build, "a PNG whose IHDR CRC is wrong", r"chart\.png.*CRC")

    d = fresh("corrupt-svg")
    p = d / "fig6/fig6.svg"
    p.write_text(p.read_text()[:-10])
    expect_errors(d, build, "an SVG that is not XML", r"fig6\.svg.*not XML")

    d = fresh("html-svg")
    (d / "bench/steps_vs_alpha.svg").write_text("<html><body>not svg</body></html>")
    expect_errors(d, build, "an SVG whose root is not <svg>", r"steps_vs_alpha\.svg.*root element")

    d = fresh("missing-image")
    (d / "denhartog/chart.svg").unlink()
    expect_errors(d, build, "a referenced image that is missing", r"chart\.svg' does not exist")

    d = fresh("changed-value")
    edit(d / "index.html", 'data-value="0.30000000000000004"', 'data-value="0.3"')
    expect_errors(d, build, "a check value changed in data-value", r"fig6#/checks/2/value")

    d = fresh("changed-shown")
    edit(d / "index.html", ">1.23457e-05<", ">1.23456e-05<")
    expect_errors(d, build, "a check value changed in the text shown", r"fig6#/checks/3/value: shows")

    d = fresh("changed-title")
    edit(d / "index.html", 'title="0.30000000000000004"', 'title="0.3000000000000001"')
    expect_errors(d, build, "a full value changed in the title", r"fig6#/checks/2/value.*title")

    d = fresh("changed-type")
    edit(d / "index.html", 'data-src="fig6#/checks/1/value" data-value="2"', 'data-src="fig6#/checks/1/value" data-value="2.0"')
    expect_errors(d, build, "an integer written as a float", r"fig6#/checks/1/value")

    d = fresh("changed-bench")
    edit(d / "index.html", 'data-value="1.4999999999999998"', 'data-value="1.5"')
    expect_errors(d, build, "a benchmark time changed", r"bench#/benchmarks/0/cpu_time")

    b2 = work / "build-changed"
    shutil.copytree(build, b2)
    edit(b2 / "reproductions/fig6/results.json", "1.2345678901234568e-05", "1.2345678901234e-05")
    expect_errors(out, b2, "a results.json value changed after the report was written", r"fig6#/checks/3/value")

    b3 = work / "build-more"
    shutil.copytree(build, b3)
    j = json.loads((b3 / "reproductions/fig6/results.json").read_text())
    j["checks"].append({"name": "added_later", "value": 1.0, "verdict": "pass"})
    (b3 / "reproductions/fig6/results.json").write_text(json.dumps(j))
    expect_errors(out, b3, "a check missing from the page", r"checks table has 6 rows, results.json 7")

    d = fresh("dropped-row")
    h = (d / "index.html").read_text()
    h2 = re.sub(r'<tr data-check="4"[^>]*>.*?</tr>', "", h, count=1)
    assert h2 != h
    (d / "index.html").write_text(h2)
    expect_errors(d, build, "a checks row removed from the page", r"check 4 \(tiny\)")

    d = fresh("duplicate-image")
    edit(d / "index.html", "</main>", '<img src="fig6/fig6.png" alt="again"></main>')
    expect_errors(d, build, "an image shown twice", r"fig6/fig6\.png' is shown 2 times")

    d = fresh("shared-reference")
    edit(d / "index.html", "</main>", "<p>see NOTES.md item 5</p></main>")
    expect_errors(d, build, "a reference to a file outside the repository", r"refers to 'NOTES\.md'")

    b8 = work / "build-typed-verdict"
    shutil.copytree(build, b8)
    j = json.loads((b8 / "reproductions/fig6/results.json").read_text())
    j["claims"][2]["verdict"] = "reproduced"  # its check failed: a typed verdict
    (b8 / "reproductions/fig6/results.json").write_text(json.dumps(j))
    r = make(b8, work / "out-typed-verdict")
    expect_errors(work / "out-typed-verdict", b8, "a claim whose verdict does not follow from its checks",
                  r"claim 2 .* says 'reproduced' but its checks give 'fail'")

    d = fresh("pin-dropped")
    h = (d / "index.html").read_text()
    h2 = re.sub(r'<td[^>]*data-src="fig6#/regression_pins/1/value"[^>]*>[^<]*</td>', "<td></td>", h, count=1)
    assert h2 != h
    (d / "index.html").write_text(h2)
    expect_errors(d, build, "a regression pin missing from its table", r"regression pin 1 \(stops_pinned\)")

    d = fresh("claims-after-checks")
    h = (d / "index.html").read_text()
    sec = h.index('<section data-figure="fig6">')
    ci = h.index('<div class="scroll"><table data-table="claims" data-figure="fig6"', sec)
    ce = h.index("</table></div>", ci) + len("</table></div>")
    claims_html = h[ci:ce]
    h = h[:ci] + h[ce:]
    end = h.index("</section>", sec)
    h = h[:end] + claims_html + h[end:]
    (d / "index.html").write_text(h)
    expect_errors(d, build, "the claims table after the checks table", r"fig6: the checks table comes before")

    d = fresh("unbalanced")
    edit(d / "index.html", "</td></tr>", "</tr>")
    expect_errors(d, build, "an unclosed <td>", r"</tr> closes <td>")

    d = fresh("unclosed-section")
    edit(d / "index.html", "</section>", "")
    expect_errors(d, build, "an unclosed <section>", r"<section> opened on line \d+ is never closed|closes <section>")

    d = fresh("external-css")
    edit(d / "index.html", "<style>", '<link rel="stylesheet" href="https://example.org/x.css"><style>')
    expect_errors(d, build, "an external stylesheet", r"external resource")

    d = fresh("absolute-image")
    edit(d / "index.html", 'src="fig6/fig6.png"', 'src="/tmp/fig6.png"')
    expect_errors(d, build, "an absolute image path", r"not a relative link")

    d = fresh("md-missing-image")
    edit(d / "README.md", "](denhartog/chart.png)", "](denhartog/other.png)")
    expect_errors(d, build, "the Markdown twin referencing other images", r"README\.md and index\.html reference different")

    d = fresh("md-changed-value")
    edit(d / "README.md", "1.2345678901234568e-05", "1.2345678901234e-05")
    expect_errors(d, build, "a value changed in the Markdown twin", r"README\.md: no checks row for fig6 'xia_vs_exact_amplitude'")

    # ---- the generator refuses unusable inputs, loudly
    for key in ("checks", "figure"):
        b4 = work / f"build-no-{key}"
        shutil.copytree(build, b4)
        j = json.loads((b4 / "reproductions/fig3/results.json").read_text())
        del j[key]
        (b4 / "reproductions/fig3/results.json").write_text(json.dumps(j))
        r = make(b4, work / f"out-no-{key}")
        expect(r.returncode == 1 and f"required key '{key}' is missing" in r.stderr,
               f"make_report fails loudly without '{key}'", r.stderr)

    b5 = work / "build-bad-json"
    shutil.copytree(build, b5)
    (b5 / "reproductions/fig3/results.json").write_text("{ not json")
    r = make(b5, work / "out-bad-json")
    expect(r.returncode == 1 and "not valid JSON" in r.stderr, "make_report fails loudly on bad JSON", r.stderr)

    b6 = work / "build-missing-image"
    shutil.copytree(build, b6)
    (b6 / "reproductions/fig6/fig6.png").unlink()
    r = make(b6, work / "out-missing-image", "--strict")
    expect(r.returncode == 1 and "fig6.png" in r.stderr, "make_report --strict fails on a missing image", r.stderr)
    r = make(b6, work / "out-missing-image")
    expect(r.returncode == 0, "without --strict it writes the report anyway", r.stderr)
    expect_errors(work / "out-missing-image", b6, "an image results.json names but the build lacks",
                  r"names 'fig6\.png', which does not exist")
    expect("Problems found" in (work / "out-missing-image/index.html").read_text(),
           "the page lists the problem at the top")

    b7 = work / "build-no-bench"
    shutil.copytree(build, b7)
    shutil.rmtree(b7 / "bench")
    shutil.rmtree(b7 / "stress")
    r = make(b7, work / "out-no-bench", "--strict")
    errs = check_report.check_report(work / "out-no-bench", b7)
    expect(r.returncode == 0 and not errs and "benchmarks not run" in (work / "out-no-bench/index.html").read_text(),
           "without benchmarks the page says 'benchmarks not run' and still checks", "; ".join(errs) + r.stderr)

    victim = work / "not-ours"
    victim.mkdir()
    (victim / "keep.txt").write_text("precious")
    r = make(build, victim)
    expect(r.returncode == 1 and (victim / "keep.txt").is_file(), "it refuses to replace a folder it did not write")

    print(f"{len(failures)} failed" if failures else "all report checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
