"""The HTML edition for screen readers, keyboards and zoom: what the theme's defaults miss.

One search control a page. pydata-sphinx-theme (0.17) puts a search field in its top header bar
unless the theme options name ``navbar_persistent``, which sphinx-book-theme (1.3) does not, so
every page showed that bar with a field and, below it, the sidebar's own field. The header bar's
is left out; the sidebar's field stays (on narrow screens, and at 200% zoom, the theme shows its
search button in the article header instead).

Upstream: sphinx-book-theme issue #986 (the near-empty header bar with a second search field,
https://github.com/executablebooks/sphinx-book-theme/issues/986). It must be code, not
``html_theme_options`` in _config.yml, because there that key replaces every theme option that
Jupyter Book makes from ``html:`` (jupyter-book issue #1194,
https://github.com/jupyter-book/jupyter-book/issues/1194). Delete this extension when #986 is fixed.
"""


def one_search_control(app, config):
    config.html_theme_options.setdefault("navbar_persistent", [])


def setup(app):
    app.connect("config-inited", one_search_control)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
