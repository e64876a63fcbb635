"""Accessibility of the HTML edition: what screen readers, keyboards and zoom get from each page.

An axe-core audit of every page in the light and the dark theme (axe-core from the npm registry,
pinned by tests/browser/axe/package-lock.json and installed by `make axe`: nothing is downloaded
at test time), run in the suite's headless Chromium: a violation of impact "serious" or
"critical" fails; the others are listed at the end of the run. Then what axe cannot judge: that
alt texts say something, that every formula carries MathML for a screen reader, that pages
reflow at 200% zoom, that the animation player and the folds of code work from the keyboard,
and that a page has one search field.
"""

import re

import pytest
from selenium.common.exceptions import TimeoutException
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support import expected_conditions
from selenium.webdriver.support.ui import WebDriverWait

BLOCKING = ("serious", "critical")
# An alt text that names a file or a kind of picture instead of saying what it shows
UNHELPFUL_ALT = re.compile(r"\.(png|jpe?g|gif|svg)\b|_images/|^(png|image|figure|plot|graph|animation)$", re.I)
SEARCH_CONTROLS = """
return [...document.querySelectorAll('.search-button__button, input[type=search], form.bd-search')]
  .filter(e => e.getClientRects().length && getComputedStyle(e).visibility !== 'hidden')
  .map(e => e.outerHTML.slice(0, 80));
"""
# Text blocks that must fit the window: a formula, a code block or the table of an animation may
# scroll in its own box (WCAG 1.4.10 exempts content that needs two dimensions), the text may not.
OVERFLOWING_TEXT = """
const width = document.documentElement.clientWidth;
const blocks = 'article.bd-article :is(p, li, dd, dt, h1, h2, h3, h4, figcaption, td, th, .admonition-title)';
return {
  pageWidth: document.documentElement.scrollWidth, windowWidth: width,
  wide: [...document.querySelectorAll(blocks)]
    .filter(e => !e.closest('pre, .highlight, .math, mjx-container, .animation'))
    .filter(e => { const r = e.getBoundingClientRect();
                   return r.width > 0 && (r.right > width + 1 || r.left < -1 || e.scrollWidth > e.clientWidth + 1); })
    .map(e => e.tagName.toLowerCase() + ': ' + e.textContent.trim().slice(0, 60)),
};
"""
@pytest.mark.parametrize("theme", ["light", "dark"])
def test_axe_finds_no_serious_violation(themed, axe, summary, page, theme):
    themed(page, theme)
    violations = axe()
    for v in violations:  # those below "serious" are listed in the run's summary
        if v["impact"] not in BLOCKING:
            summary(f"{page} ({theme}): {v['impact']} {v['id']}: {v['help']} ({v['count']} elements, e.g. {v['targets'][:2]})",
                    section="accessibility: axe-core findings below 'serious'")
    blocking = [f"{v['impact']} {v['id']} ({v['help']}): {v['count']} elements, e.g. {v['targets']}"
                for v in violations if v["impact"] in BLOCKING]
    assert blocking == [], f"{page} ({theme} theme): axe-core violations"


def test_images_have_alt_text_that_says_what_they_show(visit, page):
    for image in visit(page).images:
        if not image["inArticle"]:
            continue
        alt = (image["alt"] or "").strip()
        assert len(alt.split()) >= 4 and not UNHELPFUL_ALT.search(alt), (
            f"{page}: an image ({image['src'][:80]}) whose alt text {alt!r} does not say what it shows")


def test_every_formula_reaches_screen_readers(visit, page):
    state = visit(page).math
    assert state.get("unspoken") == 0, (
        f"{page}: {state.get('unspoken')} formulas without MathML for assistive technology (MathJax assistive-mml)")


def test_one_search_field(visit, driver, page):
    driver.get(visit(page).url)
    assert len(driver.execute_script(SEARCH_CONTROLS)) == 1, f"{page}: not exactly one visible search control"


def test_page_reflows_at_200_percent_zoom(zoomed, driver, page):
    zoomed(page)
    layout = driver.execute_script(OVERFLOWING_TEXT)
    assert layout["pageWidth"] <= layout["windowWidth"], f"{page}: the page scrolls sideways at 200% zoom"
    assert layout["wide"] == [], f"{page}: text wider than the window at 200% zoom"
    assert len(driver.execute_script(SEARCH_CONTROLS)) == 1, f"{page}: not exactly one visible search control at 200% zoom"


def focused(driver):
    return driver.switch_to.active_element


def press(driver, *keys):
    """Press ``keys`` together (Keys.SHIFT, Keys.TAB is Shift+Tab), as a reader at the keyboard does."""
    chain = ActionChains(driver)
    for key in keys[:-1]:
        chain.key_down(key)
    chain.send_keys(keys[-1])
    for key in reversed(keys[:-1]):
        chain.key_up(key)
    chain.perform()


def inside(driver, container, element):
    return driver.execute_script("return arguments[0].contains(arguments[1]);", container, element)


def test_animation_player_works_from_the_keyboard(visit, driver, pages):
    players = 0
    for page in pages:
        url = visit(page).url
        driver.get(url)
        for player in driver.find_elements(By.CSS_SELECTOR, "article.bd-article .animation"):
            players += 1
            where = f"{page}, animation {players}"
            slider = player.find_element(By.CSS_SELECTOR, "input[type=range]")
            driver.execute_script("arguments[0].scrollIntoView({block: 'center'}); arguments[0].focus();", slider)
            press(driver, Keys.SHIFT, Keys.TAB)
            outside = focused(driver)
            assert not inside(driver, player, outside), f"{where}: Shift+Tab from the slider stays in the player"
            press(driver, Keys.TAB)
            assert focused(driver) == slider, (
                f"{where}: Tab from {outside.get_attribute('outerHTML')[:80]} goes to "
                f"{focused(driver).get_attribute('outerHTML')[:80]}, not to the frame slider")
            frame = int(slider.get_attribute("value"))
            press(driver, Keys.ARROW_RIGHT)
            assert int(slider.get_attribute("value")) == frame + 1, f"{where}: the arrow key does not step the slider"
            reached = {}
            for _ in range(30):  # the slider, nine buttons, the repetition mode: then out of the player
                press(driver, Keys.TAB)
                element = focused(driver)
                if not inside(driver, player, element):
                    break
                reached[element.get_attribute("aria-label") or element.get_attribute("value")] = element
            buttons = [button.get_attribute("aria-label") for button in player.find_elements(By.TAG_NAME, "button")]
            assert buttons and set(buttons) <= set(reached), f"{where}: buttons Tab never reaches"
            frame, picture = int(slider.get_attribute("value")), player.find_element(By.TAG_NAME, "img")
            shown = picture.get_attribute("src")
            reached["Next frame"].send_keys(Keys.ENTER)
            assert int(slider.get_attribute("value")) == frame + 1, f"{where}: Enter on 'Next frame' does not step"
            assert picture.get_attribute("src") != shown, f"{where}: 'Next frame' does not change the picture"
    assert players, "no animation player (matplotlib to_jshtml) in any page"


def test_folds_of_code_open_from_the_keyboard(visit, driver, chapters):
    """Tab reaches the summary of each fold of code (MyST-NB's hide-input) in chapter 1, named by the
    words it shows, and Enter opens it: the code shows."""
    chapter = chapters[0]
    driver.get(visit(chapter).url)
    summaries = driver.find_elements(By.CSS_SELECTOR, "article.bd-article details.hide > summary")
    assert summaries, f"{chapter}: no fold of code (hide-input) to open"
    for number, summary in enumerate(summaries, 1):
        where, fold = f"{chapter}, fold {number}", summary.find_element(By.XPATH, "..")
        code = fold.find_element(By.CSS_SELECTOR, ".cell_input pre")
        assert not code.is_displayed(), f"{where}: the code shows before the fold is opened"
        driver.execute_script("arguments[0].scrollIntoView({block: 'center'}); arguments[0].focus();", summary)
        press(driver, Keys.SHIFT, Keys.TAB)
        press(driver, Keys.TAB)
        assert focused(driver) == summary, f"{where}: Tab goes to {focused(driver).get_attribute('outerHTML')[:80]}"
        assert summary.text and summary.text in summary.accessible_name, (
            f"{where}: named {summary.accessible_name!r}, showing {summary.text!r}")
        press(driver, Keys.ENTER)
        assert fold.get_attribute("open") is not None, f"{where}: Enter does not open it"
        try:  # MyST-NB fades the code in (0.3 s, from opacity 0)
            WebDriverWait(driver, 2).until(expected_conditions.visibility_of(code))
        except TimeoutException:
            pytest.fail(f"{where}: open, but its code does not show")
