"""The HTML edition for screen readers, keyboards and zoom: what the theme's defaults miss.

One search control a page. pydata-sphinx-theme (0.17) puts a search field in its top header bar
unless the theme options name ``navbar_persistent``, which sphinx-book-theme (1.3) does not, so
every page showed that bar with a field and, below it, the sidebar's own field. The header bar's
is left out; the sidebar's field stays (on narrow screens, and at 200% zoom, the theme shows its
search button in the article header instead).
"""


def one_search_control(app, config):
    config.html_theme_options.setdefault("navbar_persistent", [])


def setup(app):
    app.connect("config-inited", one_search_control)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
