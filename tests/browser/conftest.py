"""Fixtures of the browser suite: the built book served on 127.0.0.1 and one headless Chromium.

The book is read from BOOK_HTML (default: _build/html, what `make book` builds). Each page of the
table of contents is opened once (`visit`), and what a reader's browser saw there is kept for the
tests: typeset math, images, links, console messages and every network request.
"""

import base64
import functools
import http.server
import json
import shutil
import tempfile
import threading
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from tests.support.book import HTML as BOOK
from tests.support.book import ROOT, toc_documents

ARTIFACTS = ROOT / "artifacts" / "screenshots"
# axe-core, installed from the npm registry by `make axe` at the version tests/browser/axe/package-lock.json pins
AXE_PACKAGE = ROOT / "tests" / "browser" / "axe"
AXE = AXE_PACKAGE / "node_modules" / "axe-core" / "axe.min.js"
CHROMIUM = Path("/usr/bin/chromium")
CHROMEDRIVER = Path("/usr/bin/chromedriver")
WINDOW = (1280, 900)
LONGEST_SCREENSHOT = 8000  # px: full-page screenshots are cut there


PAGES = [f"{document}.html" for document in toc_documents()]
CHAPTERS = [page for page in PAGES if page.startswith("chapters/")]


@pytest.fixture(scope="session")
def pages():
    """The pages of the table of contents (paths in the built book), in reading order."""
    return PAGES


@pytest.fixture(scope="session")
def chapters():
    """The chapters' pages, in order (chapter n is chapters[n - 1])."""
    return CHAPTERS


@pytest.fixture(scope="session")
def book():
    """The built HTML book; a missing build fails the suite (it never skips)."""
    if not (BOOK / "index.html").is_file():
        pytest.fail(f"no built book at {BOOK}: run `make book` first, or set BOOK_HTML to a built _build/html")
    return BOOK


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):
        pass


@pytest.fixture(scope="session")
def site(book):
    """The book served over HTTP on 127.0.0.1 (a free port), as the base URL ending in '/'."""
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(QuietHandler, directory=str(book)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="session")
def driver():
    """One headless Debian Chromium for the whole suite, with a fresh profile and no networking of its own."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    missing = [str(path) for path in (CHROMIUM, CHROMEDRIVER) if not path.exists()]
    if missing:
        pytest.fail(f"{', '.join(missing)} missing: install Debian's chromium and chromium-driver (`make browser`)")
    profile = tempfile.mkdtemp(prefix="book-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for flag in (
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-default-apps",
        "--disable-extensions",
        "--disable-dev-shm-usage",
        "--no-proxy-server",
        f"--window-size={WINDOW[0]},{WINDOW[1]}",
        f"--user-data-dir={profile}",
    ):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    browser = webdriver.Chrome(service=Service(str(CHROMEDRIVER)), options=options)
    browser.set_page_load_timeout(60)
    browser.set_script_timeout(60)
    yield browser
    browser.quit()
    shutil.rmtree(profile, ignore_errors=True)


@dataclass
class Visit:
    """What the browser saw on one page."""

    page: str
    url: str
    math: dict
    images: list
    links: list
    refs: list
    article: dict
    console: list = field(default_factory=list)
    requests: list = field(default_factory=list)
    resources: list = field(default_factory=list)


MATH_STATE = """
const done = arguments[arguments.length - 1];
const report = (startup) => {
  const article = document.querySelector('article.bd-article') || document.body;
  const copy = article.cloneNode(true);
  copy.querySelectorAll('pre, code, script, style, mjx-container, .highlight, textarea').forEach(e => e.remove());
  const elements = [...document.querySelectorAll('.math')];
  done({
    startup: startup,
    formulas: elements.length,
    untypeset: elements.filter(e => !e.querySelector('mjx-container')).map(e => e.textContent.trim().slice(0, 80)),
    errors: [...document.querySelectorAll('mjx-merror, [data-mjx-error]')].map(
        e => e.getAttribute('data-mjx-error') || e.textContent.slice(0, 80)),
    // what a screen reader gets: the MathML MathJax puts beside each (aria-hidden) rendering
    unspoken: [...document.querySelectorAll('mjx-container')].filter(c => {
      const mathml = c.querySelector(':scope > mjx-assistive-mml > math');
      const drawn = c.querySelector(':scope > mjx-math');
      return !mathml || !mathml.textContent.trim() || !drawn || drawn.getAttribute('aria-hidden') !== 'true';
    }).length,
    text: copy.textContent,
  });
};
if (!document.querySelector('.math')) { report('no formulas'); }
else if (!window.MathJax || !window.MathJax.startup) { report('MathJax not loaded'); }
else { MathJax.startup.promise.then(() => report('resolved'), (e) => report('rejected: ' + e)); }
"""

IMAGES = """
const done = arguments[arguments.length - 1];
const images = [...document.images];
images.forEach(img => { img.loading = 'eager'; });
Promise.all(images.map(img => img.decode().catch(() => null))).then(() => done(images.map(img => ({
  src: img.currentSrc || img.src, complete: img.complete, width: img.naturalWidth,
  alt: img.getAttribute('alt'), inArticle: !!img.closest('article.bd-article')}))));
"""

LINKS = """
return [...document.querySelectorAll('a[href]')].map(a => ({
  href: a.href, raw: a.getAttribute('href'), text: a.textContent.trim().slice(0, 60),
  inArticle: !!a.closest('article.bd-article'), classes: a.className,
  download: !!a.closest('.dropdown-download-buttons')}));
"""

REFS = """
return [...document.querySelectorAll('article.bd-article a.reference.internal[href*="#"]')].map(a => ({
  href: a.href, text: a.textContent.trim().slice(0, 60)}));
"""

ARTICLE = """
const article = document.querySelector('article.bd-article');
if (!article) return {title: '', equations: {}, solutions: 0, outputs: 0};
const h1 = article.querySelector('h1');
return {
  title: h1 ? h1.innerText.replace(/#$/, '').trim() : '',
  equations: Object.fromEntries([...article.querySelectorAll("div.math[id^='equation-']")].map(
      e => [e.id, (e.querySelector('.eqno') || {textContent: ''}).textContent.replace('#', '').trim()])),
  solutions: article.querySelectorAll('.solution.dropdown').length,
  outputs: article.querySelectorAll('.cell_output').length,
};
"""


def drain_logs(browser):
    """Console messages and network request URLs since the last call."""
    console = browser.get_log("browser")
    requests = []
    for entry in browser.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message.get("method") == "Network.requestWillBeSent":
            requests.append(message["params"]["request"]["url"])
    return console, requests


def screenshot(browser, path, width=WINDOW[0]):
    """A full-page PNG of the current page, ``width`` CSS pixels wide (cut at LONGEST_SCREENSHOT px high)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    height = min(LONGEST_SCREENSHOT, browser.execute_script("return document.documentElement.scrollHeight"))
    shot = browser.execute_cdp_cmd(
        "Page.captureScreenshot",
        {"format": "png", "captureBeyondViewport": True,
         "clip": {"x": 0, "y": 0, "width": width, "height": height, "scale": 1}},
    )
    path.write_bytes(base64.b64decode(shot["data"]))


def screenshot_name(page, theme):
    return page.replace("/", "__").removesuffix(".html") + f"-{theme}.png"


def set_theme(browser, theme):
    """Choose pydata-sphinx-theme's light or dark mode as its theme switcher does (localStorage)."""
    browser.execute_script("localStorage.setItem('mode', arguments[0]); localStorage.setItem('theme', arguments[0]);", theme)


@pytest.fixture(scope="session")
def visit(driver, site, book):
    """visit(page) -> Visit: open a page once (light theme), wait for MathJax, record, screenshot."""
    cache = {}
    driver.get(site + "search.html")
    set_theme(driver, "light")

    def open_page(page):
        if page not in cache:
            if not (book / page).is_file():
                pytest.fail(f"{page} is in _toc.yml but not in the built book {book}: rebuild it")
            drain_logs(driver)
            driver.get(site + page)
            math = driver.execute_async_script(MATH_STATE)
            images = driver.execute_async_script(IMAGES)
            links = driver.execute_script(LINKS)
            refs = driver.execute_script(REFS)
            article = driver.execute_script(ARTICLE)
            resources = driver.execute_script("return performance.getEntriesByType('resource').map(r => r.name)")
            screenshot(driver, ARTIFACTS / screenshot_name(page, "light"))
            console, requests = drain_logs(driver)
            cache[page] = Visit(page, site + page, math, images, links, refs, article, console, requests, resources)
        return cache[page]

    return open_page


@pytest.fixture
def themed(driver, site, visit):
    """themed(page, theme): open a page in pydata-sphinx-theme's "light" or "dark" mode, typeset and
    screenshot it; the browser is back in the light theme after the test."""

    def open_page(page, theme):
        visit(page)
        set_theme(driver, theme)
        driver.get(site + page)
        state = driver.execute_async_script(MATH_STATE)
        driver.execute_async_script(IMAGES)
        screenshot(driver, ARTIFACTS / screenshot_name(page, theme))
        return state

    yield open_page
    set_theme(driver, "light")


@pytest.fixture
def zoomed(driver, visit):
    """zoomed(page): open a page as the window shows it at 200% zoom (half as many CSS pixels, each
    two device pixels wide), typeset and screenshot it; the zoom ends with the test."""

    def open_page(page):
        url = visit(page).url
        width, height = WINDOW[0] // 2, WINDOW[1] // 2
        driver.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                               {"width": width, "height": height, "deviceScaleFactor": 2, "mobile": False})
        driver.get(url)
        driver.execute_async_script(MATH_STATE)
        screenshot(driver, ARTIFACTS / screenshot_name(page, "zoom200"), width=width)

    yield open_page
    driver.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})


# axe.run on the whole page: its violations, each with up to five of the elements it found
AXE_RUN = """
const done = arguments[arguments.length - 1];
axe.run(document, {resultTypes: ['violations']}).then(
    results => done(results.violations.map(v => ({
      id: v.id, impact: v.impact, help: v.help,
      targets: v.nodes.slice(0, 5).map(n => n.target.join(' ')), count: v.nodes.length}))),
    error => done('axe failed: ' + error));
"""


@pytest.fixture(scope="session")
def axe_source():
    """axe.min.js, read from disk: the audit downloads nothing, and runs the axe-core that the lockfile pins."""
    pinned = json.loads((AXE_PACKAGE / "package-lock.json").read_text(encoding="utf-8"))
    pinned = pinned["packages"]["node_modules/axe-core"]["version"]
    if not AXE.is_file():
        pytest.fail(f"no axe-core at {AXE}: run `make axe` (npm ci of {AXE_PACKAGE.relative_to(ROOT)}/)")
    installed = json.loads((AXE.parent / "package.json").read_text(encoding="utf-8"))["version"]
    if installed != pinned:
        pytest.fail(f"axe-core {installed} installed, {pinned} pinned: run `make axe`")
    return AXE.read_text(encoding="utf-8")


@pytest.fixture(scope="session")
def axe(driver, axe_source):
    """axe(): the axe-core violations of the page the browser shows (axe.min.js injected into it first)."""

    def audit():
        driver.execute_script(axe_source)
        violations = driver.execute_async_script(AXE_RUN)
        assert isinstance(violations, list), violations
        return violations

    return audit


def pytest_generate_tests(metafunc):
    """`page` runs a test on every page of the table of contents, `chapter` on every chapter."""
    if "page" in metafunc.fixturenames:
        metafunc.parametrize("page", PAGES)
    if "chapter" in metafunc.fixturenames:
        metafunc.parametrize("chapter", CHAPTERS)
