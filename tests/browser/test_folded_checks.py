"""The checks one click away: every check cell is folded, every labelled display has its mark, and a
mark's link opens its check, whose code and output are then shown.

The check cells are those tagged ``check`` (booktie.sphinx; tests/book/test_reading.py holds every
cell that calls a check to the tag). What a check prints ("holds numerically", "is tied to its
check") must never be read outside a closed fold.
"""

from selenium.common.exceptions import TimeoutException
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import WebDriverWait

from tests.support.check_cells import CHECK_OUTPUT

PAGE_STATE = """
const article = document.querySelector('article.bd-article');
const shown = node => node.getClientRects().length > 0 && !node.closest('details:not([open])');
const cells = [...article.querySelectorAll('div.cell.tag_check')];
return {
  checks: cells.length,
  unfolded: cells.filter(c => !c.querySelector(':scope > details')).map(c => c.id || c.textContent.slice(0, 60)),
  displays: [...article.querySelectorAll('div.math[id^="equation-"]')].length,
  marks: [...article.querySelectorAll('p.booktie-mark-line .booktie-mark')].map(m => m.getAttribute('href')),
  shownText: [...article.querySelectorAll('div.cell .output, div.cell pre')].filter(shown)
    .map(n => n.textContent).join('\\n'),
};
"""


def test_checks_are_folded_and_marked(visit, driver, site, chapter):
    visit(chapter)
    driver.get(site + chapter)
    state = driver.execute_script(PAGE_STATE)
    assert state["checks"] or not state["displays"], f"{chapter}: labelled displays but no check cell"
    assert state["unfolded"] == [], f"{chapter}: check cells without a fold"
    assert len(state["marks"]) == state["displays"], \
        f"{chapter}: {state['displays']} labelled displays but {len(state['marks'])} marks"
    assert all(state["marks"]), f"{chapter}: a mark without a link to its check"
    assert not CHECK_OUTPUT.search(state["shownText"]), \
        f"{chapter}: a check's output is shown outside a fold: {CHECK_OUTPUT.search(state['shownText']).group(0)!r}"


def test_a_mark_opens_its_check(visit, driver, site, chapter):
    visit(chapter)
    driver.get(site + chapter)
    marks = driver.find_elements(By.CSS_SELECTOR, "p.booktie-mark-line a.booktie-mark")
    if not marks:  # a chapter without labelled displays (the summary)
        assert not driver.find_elements(By.CSS_SELECTOR, "article div.math[id^='equation-']"), f"{chapter}: no mark"
        return
    mark = marks[0]
    target = mark.get_attribute("href").split("#", 1)[1]
    fold = driver.find_element(By.CSS_SELECTOR, f"[id='{target}'] > details")
    assert fold.get_attribute("open") is None, f"{chapter}: the check {target} is open before the reader asks"
    driver.execute_script("arguments[0].click();", mark)  # a script's click: layout may still move while MathJax typesets
    WebDriverWait(driver, 10).until(lambda _: fold.get_attribute("open") is not None)
    code = fold.find_element(By.CSS_SELECTOR, ".cell_input pre")
    output = fold.find_element(By.CSS_SELECTOR, ".cell_output")
    try:  # laid out once the browser gets to it: a busy machine (MathJax typesetting the page) takes seconds
        WebDriverWait(driver, 30).until(lambda _: code.is_displayed())
    except TimeoutException:
        pass  # the assertion below says what is missing
    assert code.is_displayed() and code.text.strip(), f"{chapter}: the opened check {target} shows no code"
    assert output.is_displayed() and CHECK_OUTPUT.search(output.text), \
        f"{chapter}: the opened check {target} shows no check output: {output.text[:200]!r}"
