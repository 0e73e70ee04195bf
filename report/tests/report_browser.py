#!/usr/bin/env python3
"""ctest report_browser (label browser): render the report in headless Chromium and check the
screenshot is a real page: a valid 1280-pixel-wide PNG, not blank, showing the verdict colours.

    python3 report/tests/report_browser.py --workdir DIR [--build BUILD]

Renders the fixture report, and the real one too when BUILD has reproductions/*/results.json.
The screenshots stay in DIR (fixture.png, real.png) for a person to look at.
Exit code 77 (ctest: skipped) when /usr/bin/chromium is not installed.
"""

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import pngtools  # noqa: E402

CHROMIUM = Path("/usr/bin/chromium")
# Background colours of the verdict classes in make_report.py's stylesheet.
VERDICT_BG = {"pass/reproduced": (0xDF, 0xF3, 0xE4), "fail/not reproduced": (0xFB, 0xE0, 0xE0),
              "documented discrepancy": (0xFF, 0xF0, 0xC8)}


def screenshot(page: Path, shot: Path) -> str | None:
    profile = tempfile.mkdtemp(prefix="report-chromium-")
    try:
        cmd = [str(CHROMIUM), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               f"--user-data-dir={profile}", f"--screenshot={shot}", "--window-size=1280,4000",
               page.resolve().as_uri()]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        if not shot.is_file():
            return f"chromium wrote no screenshot (exit {r.returncode}): {r.stderr[-2000:]}"
        return None
    except subprocess.TimeoutExpired:
        return "chromium timed out"
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def inspect(shot: Path, want_colours: list[str]) -> list[str]:
    errors = []
    data = shot.read_bytes()
    try:
        w, h, ch, rows = pngtools.decode(data)
    except ValueError as e:
        return [f"{shot}: not a readable PNG: {e}"]
    if w != 1280:
        errors.append(f"{shot}: width {w}, expected 1280")
    counts = {}
    nonwhite = total = 0
    for y in range(0, h, 4):
        row = rows[y]
        for x in range(0, w * ch, 4 * ch):
            px = tuple(row[x:x + 3]) if ch >= 3 else (row[x],) * 3
            counts[px] = counts.get(px, 0) + 1
            total += 1
            if px != (255, 255, 255):
                nonwhite += 1
    frac = nonwhite / max(total, 1)
    print(f"  {shot.name}: {w}x{h}, {len(counts)} colours sampled, {100 * frac:.1f}% not white")
    if len(counts) < 20:
        errors.append(f"{shot}: only {len(counts)} distinct colours: the page looks blank")
    if frac < 0.02:
        errors.append(f"{shot}: {100 * frac:.2f}% of the pixels are not white: the page looks blank")
    for name in want_colours:
        rgb = VERDICT_BG[name]
        n = sum(c for px, c in counts.items() if all(abs(p - q) <= 3 for p, q in zip(px, rgb)))
        if n == 0:
            errors.append(f"{shot}: the '{name}' verdict colour {rgb} does not appear: is the stylesheet applied?")
    return errors


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--workdir", required=True, type=Path)
    ap.add_argument("--build", type=Path)
    a = ap.parse_args()
    if not CHROMIUM.exists():
        print(f"report_browser: SKIP: {CHROMIUM} is not installed (apt-get install chromium)")
        return 77
    a.workdir.mkdir(parents=True, exist_ok=True)
    make = [sys.executable, str(HERE.parent / "make_report.py")]
    errors = []
    jobs = [("fixture", HERE / "fixture", list(VERDICT_BG))]
    if a.build and any((a.build / "reproductions").glob("*/results.json")):
        jobs.append(("real", a.build, []))
    for name, build, colours in jobs:
        out = a.workdir / f"report-{name}"
        r = subprocess.run(make + ["--build", str(build), "--out", str(out)])
        if r.returncode != 0:
            errors.append(f"{name}: make_report.py failed")
            continue
        shot = a.workdir / f"{name}.png"
        if shot.exists():
            shot.unlink()
        err = screenshot(out / "index.html", shot)
        if err:
            errors.append(f"{name}: {err}")
            continue
        errors += inspect(shot, colours)
    for e in errors:
        print(f"report_browser: {e}")
    print("report_browser: " + (f"{len(errors)} problem(s)" if errors else
                                f"rendered {', '.join(j[0] for j in jobs)}; screenshots in {a.workdir}"))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
