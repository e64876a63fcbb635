"""The built book as a reader's browser sees it (headless Chromium on the book served at 127.0.0.1).

Every page of _toc.yml is opened once; see conftest.py. Screenshots go to artifacts/screenshots/.
"""

import functools
import re
import urllib.error
import urllib.request
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import urldefrag, urlsplit

import jupytext
import nbformat
import pytest
from selenium.webdriver.common.by import By
from selenium.webdriver.support import expected_conditions
from selenium.webdriver.support.ui import WebDriverWait

from grading.authoring.equations import LOCAL_BOOK
from tests.support.book import CONFIG, HTML, PDF, PDF_NAME

ROOT = Path(__file__).resolve().parents[2]

# Raw TeX left in the visible text (outside code): a formula MathJax did not typeset.
RAW_MATH = re.compile(r"\$\$|\\\(|\\\)|\\\[|\\\]|\\begin\{|\$\\|\$[^\s$][^$\n]{0,60}[^\s$]\$|\$[A-Za-z]\$")
# Console errors a healthy page may show: only the browser's own request for a favicon the book has none of.
CONSOLE_ALLOWED = re.compile(r"/favicon\.ico ")
# Schemes of requests that never leave the machine.
LOCAL_SCHEMES = ("data:", "blob:", "about:", "chrome-extension:", "chrome:")


class Anchors(HTMLParser):
    """The ids (and <a name>s) of an HTML page, the targets a #fragment can land on, with their classes."""

    def __init__(self):
        super().__init__()
        self.ids = {}

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        classes = frozenset((attrs.get("class") or "").split())
        if attrs.get("id"):
            self.ids[attrs["id"]] = classes
        if tag == "a" and attrs.get("name"):
            self.ids[attrs["name"]] = classes


# Straight to the book's server on 127.0.0.1, whatever proxy the environment names.
DIRECT = urllib.request.build_opener(urllib.request.ProxyHandler({}))


@functools.cache
def fetch(url):
    """(HTTP status, content type, body) of a same-site URL."""
    try:
        with DIRECT.open(url, timeout=30) as response:
            return response.status, response.headers.get_content_type(), response.read()
    except urllib.error.HTTPError as error:
        return error.code, "", b""


@functools.cache
def anchors(url):
    """{id: classes of its element} of the page at ``url``."""
    parser = Anchors()
    parser.feed(fetch(url)[2].decode("utf-8", errors="replace"))
    return parser.ids


def same_site_links(visit_record, site):
    return [link for link in visit_record.links if link["href"].startswith(site)]


def in_viewport(driver, element):
    return driver.execute_script(
        "const r = arguments[0].getBoundingClientRect(); return r.bottom > 0 && r.top < window.innerHeight;", element
    )


def wait_for_math(driver):
    driver.execute_async_script(
        "const done = arguments[arguments.length - 1];"
        "(window.MathJax && MathJax.startup ? MathJax.startup.promise : Promise.resolve()).then(() => done(), () => done());"
    )


# --- every page -----------------------------------------------------------------------------------


def test_math_is_typeset(visit, page):
    state = visit(page).math
    if state["formulas"]:
        assert state["startup"] == "resolved", f"{page}: MathJax {state['startup']}"
    else:
        assert state["startup"] == "no formulas"
    assert state["untypeset"] == [], f"{page}: formulas MathJax left as TeX"
    assert state["errors"] == [], f"{page}: MathJax errors"
    raw = sorted({match.group(0) for match in RAW_MATH.finditer(state["text"])})
    assert raw == [], f"{page}: raw TeX in the visible text: {raw}"


def test_images_load(visit, page):
    broken = [image["src"] for image in visit(page).images if not (image["complete"] and image["width"] > 0)]
    assert broken == [], f"{page}: images that did not load"


def test_internal_links_and_anchors_resolve(visit, site, page):
    record = visit(page)
    broken = []
    for link in same_site_links(record, site):
        target, fragment = urldefrag(link["href"])
        status, content_type, _ = fetch(target)
        if status != 200:
            broken.append(f"{link['raw']} -> HTTP {status}")
        elif fragment and content_type == "text/html" and fragment not in anchors(target):
            broken.append(f"{link['raw']} -> no id {fragment!r} in {urlsplit(target).path}")
    assert broken == [], f"{page}: broken links"
    assert same_site_links(record, site), f"{page}: no internal link at all (navigation missing?)"


def test_console_has_no_errors(visit, page):
    errors = [
        entry["message"]
        for entry in visit(page).console
        if entry["level"] == "SEVERE" and not CONSOLE_ALLOWED.search(entry["message"])
    ]
    assert errors == [], f"{page}: console errors"


def test_no_request_leaves_localhost(visit, site, page):
    record = visit(page)
    assert record.requests, f"{page}: no network request recorded (performance log not working?)"
    outside = sorted(
        {url for url in record.requests + record.resources if not (url.startswith(site) or url.startswith(LOCAL_SCHEMES))}
    )
    assert outside == [], f"{page}: requests that leave 127.0.0.1"


# --- cross-references -----------------------------------------------------------------------------


def cross_references(visit, site, pages, kind):
    """Every in-article cross-reference of the book whose target id matches `kind`."""
    refs = {}
    for page in pages:
        for ref in visit(page).refs:
            target, fragment = urldefrag(ref["href"])
            if target.startswith(site) and kind(fragment, anchors(target)):
                refs.setdefault(ref["href"], (page, ref["text"]))
    return refs


def followed(driver, refs):
    """Follow each cross-reference as a reader does (ordered by target page, so each page loads once).

    Yields (target element, once MathJax has laid the page out; a description for messages).
    """
    for href, (page, text) in sorted(refs.items(), key=lambda item: urldefrag(item[0])):
        driver.get(href)
        wait_for_math(driver)
        yield driver.find_element(By.ID, urldefrag(href)[1]), f"{page}: {text} -> {href}"


def test_equation_references_land_on_the_equation(visit, driver, site, pages):
    refs = cross_references(visit, site, pages, lambda fragment, ids: "math" in ids.get(fragment, ()))
    assert refs, "no {eq} cross-reference in any page of the book"
    for target, where in followed(driver, refs):
        assert "math" in target.get_attribute("class").split(), where
        assert target.find_elements(By.CSS_SELECTOR, "mjx-container[display='true']"), f"{where}: not a typeset equation"
        assert re.search(r"\(\d+(\.\d+)*\)", target.find_element(By.CLASS_NAME, "eqno").text), f"{where}: no number"
        assert in_viewport(driver, target), f"{where}: the equation is not on screen"


def test_proposition_references_land_on_the_box(visit, driver, site, pages):
    refs = cross_references(visit, site, pages, lambda fragment, ids: "proof" in ids.get(fragment, ()))
    assert refs, "no {prf:ref} cross-reference to a proposition (or theorem, lemma) box in any page"
    for target, where in followed(driver, refs):
        assert "admonition" in target.get_attribute("class").split(), f"{where}: not a proposition box"
        assert target.find_element(By.CLASS_NAME, "admonition-title").text, f"{where}: a box without a title"
        assert in_viewport(driver, target), f"{where}: the box is not on screen"


# --- reader features ------------------------------------------------------------------------------


def test_search_finds_rodrigues(driver, site, book):
    driver.get(site + "search.html?q=Rodrigues")
    results = WebDriverWait(driver, 30).until(
        expected_conditions.presence_of_all_elements_located((By.CSS_SELECTOR, "#search-results ul.search li"))
    )
    assert results, "search.html?q=Rodrigues found nothing"
    assert "Rodrigues" in driver.find_element(By.ID, "search-results").text


def test_chapters_and_equations_are_numbered(visit, chapters, chapter):
    number = chapters.index(chapter) + 1
    article = visit(chapter).article
    assert article["title"].startswith(f"{number}. "), f"{chapter}: title {article['title']!r} is not numbered {number}."
    wrong = {label: eqno for label, eqno in article["equations"].items() if not re.fullmatch(rf"\({number}\.\d+\)", eqno)}
    assert wrong == {}, f"{chapter}: equations not numbered ({number}.k)"


def test_chapter_links_the_notation_page(visit, site, chapter):
    article_links = [link for link in visit(chapter).links if link["inArticle"]]
    to_notation = [link for link in article_links if urlsplit(link["href"]).path.endswith("/notation.html")]
    assert to_notation, f"{chapter}: the text links nowhere to the notation page (notation.md)"


def test_chapter_downloads_as_a_notebook(visit, driver, chapter):
    record = visit(chapter)
    buttons = [link["href"] for link in record.links if link["download"] and link["href"].endswith(".ipynb")]
    assert buttons, f"{chapter}: no .ipynb in the download menu"
    href = buttons[0]
    text = driver.execute_async_script(  # as the browser downloads it, from the book's origin
        "const done = arguments[arguments.length - 1];"
        "fetch(arguments[0]).then(r => r.ok ? r.text() : 'HTTP ' + r.status).then(done, e => done(String(e)));",
        href,
    )
    notebook = nbformat.reads(text, as_version=4)
    nbformat.validate(notebook)
    source = jupytext.read(ROOT / chapter.replace(".html", ".md"))
    code = [cell.source for cell in notebook.cells if cell.cell_type == "code"]
    assert code == [cell.source for cell in source.cells if cell.cell_type == "code"], (
        f"{href}: not the code of {chapter.replace('.html', '.md')} (is the built book older than the chapter?)")
    assert notebook.metadata.kernelspec.name == "python3"
    if record.article["outputs"]:
        assert any(cell.get("outputs") for cell in notebook.cells), f"{href}: the page shows outputs, the notebook none"


def test_every_page_offers_the_book_as_a_pdf(visit, page):
    offered = [link["href"] for link in visit(page).links
               if link["download"] and urlsplit(link["href"]).path.endswith("/" + PDF_NAME)]
    assert offered, f"{page}: the download menu offers no {PDF_NAME} (was `make pdf` run before the HTML build?)"
    status, _, body = fetch(offered[0])
    assert status == 200 and body == PDF.read_bytes(), f"{offered[0]}: not the PDF that `make pdf` built, {PDF}"


def test_exercise_notebooks_download_from_the_running_exercises_page(visit):
    exercises = sorted((ROOT / "exercises").glob("*.ipynb"))
    assert exercises, "no exercise notebook in exercises/"
    offered = {urlsplit(link["href"]).path.rsplit("/", 1)[-1]: link["href"]
               for link in visit("running-exercises.html").links if link["inArticle"] and "/_downloads/" in link["href"]}
    address = (CONFIG.get("html") or {}).get("baseurl", "").rstrip("/") or HTML.as_uri()
    for path in exercises:
        assert path.name in offered, f"running-exercises.md offers no download of exercises/{path.name}"
        status, _, body = fetch(offered[path.name])
        # exercises/ as committed, but linking the book it came from (_ext/exercise_downloads.py)
        want = path.read_text(encoding="utf-8").replace(f"]({LOCAL_BOOK}/", f"]({address}/")
        assert status == 200 and body.decode() == want, f"{offered[path.name]}: not exercises/{path.name}, relinked"
        assert LOCAL_BOOK not in body.decode(), f"{offered[path.name]} still links {LOCAL_BOOK}"


def test_downloaded_exercises_link_pages_and_equations_of_this_book():
    """Each equation link of a downloaded exercise (here: to this build, as file://) lands on an
    existing page and on that page's equation."""
    if (CONFIG.get("html") or {}).get("baseurl"):
        pytest.skip("html.baseurl is set: the links go to the published book, not to this build")
    downloads = sorted((HTML / "_downloads").glob("*/ex*.ipynb"))
    assert downloads, f"no exercise notebook under {HTML / '_downloads'}"
    links = [link for path in downloads for link in re.findall(r"\]\((file://[^)\s]+)\)", path.read_text())]
    assert links, "the downloaded exercises link no equation of the book"
    for link in links:
        page, fragment = urldefrag(link)
        target = Path(urlsplit(page).path)
        assert target.is_file() and HTML in target.parents, f"{link}: no page of the built book {HTML}"
        anchors = Anchors()
        anchors.feed(target.read_text(encoding="utf-8"))
        assert fragment in anchors.ids, f"{link}: {target.name} has no #{fragment}"


def test_collapsible_solutions(visit, driver, site, pages):
    found = []
    for page in [p for p in pages if visit(p).article["solutions"]]:
        driver.get(site + page)
        for solution in driver.find_elements(By.CSS_SELECTOR, "article.bd-article .solution.dropdown"):
            body = solution.find_element(By.CSS_SELECTOR, ".admonition-title ~ *")
            assert not body.is_displayed(), f"{page}: a solution is open before the reader asks"
            driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", solution)
            solution.find_element(By.CSS_SELECTOR, "button.toggle-button").click()
            WebDriverWait(driver, 5).until(lambda _, body=body: body.is_displayed())
            found.append(page)
    assert found, "no collapsible {solution} (sphinx-exercise, :class: dropdown) in any page"


def test_bibliography_lists_the_references(visit, driver, site, pages):
    page = "bibliography.html"
    visit(page)
    driver.get(site + page)
    entries = driver.find_elements(By.CSS_SELECTOR, "article.bd-article .citation, article.bd-article dl.citation > dt")
    assert entries, "the bibliography page lists no reference"
    cited = {urldefrag(link["href"])[1] for p in pages for link in visit(p).links
             if link["inArticle"] and "bibliography.html#" in link["href"]}
    assert cited, "no {cite} in any page links to the bibliography"


def luminance(css_color):
    """Relative luminance (WCAG) of a CSS rgb()/rgba() colour."""
    channels = [int(value) / 255 for value in re.findall(r"[\d.]+", css_color)[:3]]
    linear = [c / 12.92 if c <= 0.03928 else ((c + 0.055) / 1.055) ** 2.4 for c in channels]
    return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2]


def contrast(foreground, background):
    lighter, darker = sorted((luminance(foreground), luminance(background)), reverse=True)
    return (lighter + 0.05) / (darker + 0.05)


@pytest.mark.parametrize("theme", ["light", "dark"])
def test_theme_is_readable(themed, driver, book, chapters, theme):
    """Text contrast (WCAG AAA, 7:1) in both themes, on the first chapter with a figure."""
    page = next((c for c in chapters if "<img" in (book / c).read_text(encoding="utf-8")), chapters[0])
    state = themed(page, theme)
    assert driver.execute_script("return document.documentElement.dataset.theme") == theme
    assert state["errors"] == [] and state["untypeset"] == []
    colours = driver.execute_script(
        "const p = document.querySelector('article.bd-article p');"
        "return [getComputedStyle(p).color, getComputedStyle(document.body).backgroundColor];"
    )
    assert contrast(*colours) >= 7, f"{page} ({theme}): text {colours[0]} on {colours[1]}"
    for image in driver.find_elements(By.CSS_SELECTOR, "article.bd-article .cell_output img, article.bd-article figure img"):
        paper = image.value_of_css_property("background-color")
        if theme == "dark":
            assert luminance(paper) > 0.9, f"{page}: a figure on {paper} in the dark theme"
