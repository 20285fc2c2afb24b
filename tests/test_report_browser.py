"""report.html in a real browser: headless Chromium (Debian's package) driven by Playwright for Python.

The page is opened from a file:// path; any console error, page error or
failed request fails the test (and so does any request that leaves the disk). Playwright's
``launch`` gives the browser a fresh, temporary user-data-dir. The coil-in view's slider is moved with the
mouse and the drawn dragon (the SVG paths of its benches) must change. A
screenshot is saved beside the page.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]

sync_api = pytest.importorskip("playwright.sync_api", reason="Playwright for Python is not installed")
if not Path(CHROMIUM).is_file():
    pytest.skip(f"no Chromium at {CHROMIUM} (Debian's chromium: scripts/install-system-deps.sh)",
                allow_module_level=True)

# The benches of the coil-in view, as drawn: every filled path of its colour-step traces.
_DRAWN_BENCHES = """() => Array.from(document.querySelectorAll('#view-coil .scatterlayer .trace path.js-fill'))
                         .map(p => p.getAttribute('d') || '').join('|')"""

# Where the head bench's hover point (the last trace's first point) is on the screen (CSS pixels).
_HEAD_BENCH_ON_SCREEN = """() => {
    const gd = document.getElementById('view-coil'), xa = gd._fullLayout.xaxis, ya = gd._fullLayout.yaxis;
    const hover = gd.data[gd.data.length - 1], box = gd.getBoundingClientRect();
    return [box.left + xa._offset + xa.l2p(hover.x[0]), box.top + ya._offset + ya.l2p(hover.y[0])];
}"""


@pytest.fixture(scope="module")
def page_path(tmp_path_factory, dragon) -> Path:
    from dragon_mj import api
    from dragon_mj.cli import run
    from dragon_mj.scenario import Scenario

    scenario = Scenario()
    answers = [api.QUESTIONS[q](dragon, scenario) for q in (1, 2, 4)]
    out = tmp_path_factory.mktemp("report")
    run.write_figures_and_page(out, answers, dragon, scenario)
    return out / "report.html"


def test_report_opens_offline_and_the_slider_redraws_the_dragon(page_path, tmp_path):
    problems = []
    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            context = browser.new_context(viewport={"width": 1280, "height": 900})
            page = context.new_page()
            page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}") if m.type == "error" else None)
            page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
            page.on("requestfailed", lambda r: problems.append(f"request failed: {r.url} {r.failure}"))
            page.on("request", lambda r: problems.append(f"network request: {r.url}")
                    if not r.url.startswith(("file:", "data:", "blob:", "about:")) else None)
            page.goto(page_path.as_uri(), wait_until="load")
            page.wait_for_selector("#view-coil .slider-rail-rect", timeout=30000)
            page.wait_for_selector("#view-turn .slider-rail-rect", timeout=30000)
            assert page.evaluate("() => typeof Plotly") == "object"
            # The answers are on the page: the termination time as summary.json holds it.
            assert "412.47383" in page.inner_text("table.summary[data-question='2']")
            assert page.text_content("#view-coil .slider-group > text.slider-label") == "t = 0 s"
            before = page.evaluate(_DRAWN_BENCHES)
            assert before.count("M") > 200, "the coil-in view draws every bench"
            page.locator("#view-coil").scroll_into_view_if_needed()
            rail = page.locator("#view-coil .slider-rail-rect").bounding_box()
            page.mouse.click(rail["x"] + 0.7 * rail["width"], rail["y"] + rail["height"] / 2)
            page.wait_for_function(f"(b) => ({_DRAWN_BENCHES})() !== b", arg=before, timeout=10000)
            after = page.evaluate(_DRAWN_BENCHES)
            assert after != before
            label = page.text_content("#view-coil .slider-group > text.slider-label")
            assert label.startswith("t = ") and label != "t = 0 s"
            # Hovering over the head bench names it, with its speed and its closest non-neighbour.
            x, y = page.evaluate(_HEAD_BENCH_ON_SCREEN)
            page.mouse.move(x, y)
            page.wait_for_selector("#view-coil .hovertext", timeout=10000)
            hover = page.text_content("#view-coil .hovertext")
            assert "bench 1 (head" in hover and "m/s" in hover and "closest non-neighbour" in hover
            shot = page_path.parent / "report.png"
            page.screenshot(path=str(shot), full_page=False)
            shutil.copy(shot, tmp_path / "report.png")
            assert shot.stat().st_size > 10000
        finally:
            browser.close()
    assert not problems, "\n".join(problems)
