"""Lighthouse scores of the book on a phone, served compressed.

Lighthouse (npm, pinned in ``package.json``) with its default mobile preset
(Moto G power viewport, simulated slow 4G and 4x CPU slowdown) audits the
home page and every notebook page, served gzip-compressed as a static host
serves them (``benchmarks/serve.py``), in Debian's Chromium (``CHROME_PATH``,
default ``/usr/bin/chromium``).  Each page is audited three times and the
median of each score and metric is reported: scores move by a few points
with the load of a shared machine.  Goals: performance >= 90,
accessibility 100, best practices 100, SEO >= 95.  Run on its own with
``python benchmarks/lighthouse.py [--runs N] [PAGE ...]``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from common import CHROMIUM, ROOT, Row, find_site
from serve import serve_compressed

LIGHTHOUSE = ROOT / "node_modules" / ".bin" / "lighthouse"
CATEGORIES = ("performance", "accessibility", "best-practices", "seo")
GOALS = {"performance": 90, "accessibility": 100, "best-practices": 100, "seo": 95}
METRICS = {"first-contentful-paint": "FCP", "largest-contentful-paint": "LCP",
           "total-blocking-time": "TBT", "cumulative-layout-shift": "CLS", "dom-size": "DOM"}
RUNS = 3
FLAGS = ("--headless=new --no-sandbox --disable-gpu --disable-dev-shm-usage "
         "--disable-background-networking --disable-component-update --disable-sync "
         "--no-first-run")


def home(site):
    """The home page: where ``index.html`` redirects (jupyter-book writes a
    meta refresh to the root document), else ``index.html``."""
    import re

    text = (site / "index.html").read_text(encoding="utf-8")
    match = re.search(r'http-equiv="Refresh" content="0; url=([^"]+)"', text)
    return match.group(1) if match else "index.html"


def pages(site):
    """The home page and every notebook page, relative to `site`."""
    return [home(site)] + [str(p.relative_to(site)) for p in
                           sorted((site / "notebooks").glob("*.html"))]


def audit(url, log=print, save=None):
    """One Lighthouse run on `url`: ({category: score 0-100}, {metric: value
    in ms or unitless}, {audit id: title} of the failed audits).  `save`: a
    path to keep the full JSON report at (its trace summaries: main-thread
    work by category, long tasks, DOM size)."""
    if not LIGHTHOUSE.exists():
        raise RuntimeError(f"{LIGHTHOUSE} is missing: run npm ci (./dev setup)")
    env = dict(os.environ, CHROME_PATH=os.environ.get("CHROME_PATH", str(CHROMIUM)))
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "report.json"
        cmd = [str(LIGHTHOUSE), url, "--quiet", "--output=json", f"--output-path={out}",
               f"--only-categories={','.join(CATEGORIES)}", f"--chrome-flags={FLAGS}"]
        done = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
        if done.returncode != 0 or not out.exists():
            raise RuntimeError(f"lighthouse failed on {url}: {done.stderr[-2000:]}")
        report = json.loads(out.read_text())
        if save is not None:
            Path(save).parent.mkdir(parents=True, exist_ok=True)
            Path(save).write_text(out.read_text())
    scores = {c: round(100 * (report["categories"][c]["score"] or 0)) for c in CATEGORIES}
    metrics = {m: report["audits"][m]["numericValue"] for m in METRICS}
    # the page's element count (Lighthouse's dom-size audit, not scored)
    metrics["dom-size"] = report["audits"]["dom-size"].get("numericValue", 0)
    failed = {}
    for category in CATEGORIES:
        for ref in report["categories"][category]["auditRefs"]:
            item = report["audits"][ref["id"]]
            if ref.get("weight", 0) > 0 and item.get("score") is not None and item["score"] < 0.9:
                failed[ref["id"]] = item["title"]
    return scores, metrics, failed


def measure(site, relatives, runs=RUNS, log=print, save=None):
    """{page: (median scores, median metrics, failed audits of any run)};
    `save`: a folder for the JSON reports (PAGE-RUN.json)."""
    results = {}
    with serve_compressed(site) as base:
        for relative in relatives:
            runs_of_page = []
            for k in range(runs):
                report = None if save is None else \
                    Path(save) / f"{relative.replace('/', '_').removesuffix('.html')}-{k + 1}.json"
                runs_of_page.append(audit(f"{base}/{relative}", log=log, save=report))
                scores = runs_of_page[-1][0]
                log(f"lighthouse {relative} run {k + 1}/{runs}: "
                    + ", ".join(f"{c} {scores[c]}" for c in CATEGORIES))
            median_scores = {c: statistics.median(r[0][c] for r in runs_of_page)
                             for c in CATEGORIES}
            median_metrics = {m: statistics.median(r[1][m] for r in runs_of_page)
                              for m in METRICS}
            failed = {}
            for r in runs_of_page:
                failed.update(r[2])
            results[relative] = (median_scores, median_metrics, failed)
    return results


def _metric_text(metrics):
    return ", ".join(f"{short} {metrics[m]:.3f}" if short == "CLS"
                     else f"{short} {metrics[m]:.0f}" if short == "DOM"
                     else f"{short} {metrics[m] / 1000:.1f} s" if short != "TBT"
                     else f"{short} {metrics[m]:.0f} ms" for m, short in METRICS.items())


def run(site=None, log=print, runs=RUNS, relatives=None, save=None):
    """Rows (one per page) and notes (the audits below 0.9 in some run)."""
    site = find_site(site)
    if site is None:
        raise RuntimeError("no built book: run ./dev build first")
    results = measure(site, relatives or pages(site), runs=runs, log=log, save=save)
    rows, notes = [], []
    for relative, (scores, metrics, failed) in results.items():
        ok = all(scores[c] >= GOALS[c] for c in CATEGORIES)
        measured = " / ".join(f"{scores[c]:g}" for c in CATEGORIES) + f" ({_metric_text(metrics)})"
        rows.append(Row(f"7 lighthouse (median of {runs})", "perf / a11y / best practices / SEO",
                        relative.removesuffix(".html"), measured,
                        "≥ 90 / 100 / 100 / ≥ 95", ok))
        if failed:
            notes.append(f"Lighthouse on `{relative}`: audits below 0.9 in some run: "
                         + "; ".join(f"`{k}` ({v})" for k, v in sorted(failed.items())))
    return rows, notes


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pages", nargs="*", help="pages relative to the site "
                        "(default: the home page and every notebook page)")
    parser.add_argument("--runs", type=int, default=RUNS)
    parser.add_argument("--site", help="built book (default: _build/html)")
    parser.add_argument("--save", help="folder to keep the JSON reports in (e.g. test-artifacts/"
                        "lighthouse): main-thread work, long tasks, DOM size per run")
    args = parser.parse_args(argv)
    log = lambda message: print(message, file=sys.stderr, flush=True)  # noqa: E731
    rows, notes = run(site=args.site or ROOT / "_build" / "html", log=log, runs=args.runs,
                      relatives=args.pages or None, save=args.save)
    for row in rows:
        print(f"{row.model}: {row.measured} {row.mark()}")
    for note in notes:
        print("-", note)


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    main()
