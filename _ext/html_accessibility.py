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
https://github.com/jupyter-book/jupyter-book/issues/1194). Delete this part when #986 is fixed.

Names that hold the words a control shows (WCAG 2.5.3, label in name: a voice-control user says
what they see). MyST-NB's folds of code, the sidebar's search button and the colour-mode button
each carried an ``aria-label`` without their visible words: :func:`visit_fold`, :data:`TEMPLATE_MENDS`.
"""

from html import escape

from myst_nb.sphinx_ import HideCodeCellNode, depart_HideCellInput
from sphinx.errors import ExtensionError

#: template -> [(markup of pydata-sphinx-theme 0.17.1's component, what it becomes)], each found
#: exactly once, else the build fails (a new theme: check again, delete what it fixed). The search
#: button shows "Search Ctrl+K" but was named "Search": without its aria-label, its name is what it
#: shows. The colour-mode icons' titles ("Light", "Dark", "System Settings") become the visible text
#: of Font Awesome's SVGs, not in the name "Color mode": the icons are decoration (the tooltip stays).
#: Upstream: no issue found on label in name; pydata-sphinx-theme PR #2340, not in 0.17.1, replaces
#: the colour-mode button by a menu (https://github.com/pydata/pydata-sphinx-theme/pull/2340).
TEMPLATE_MENDS = {
    "search-button-field.html": [('''title="{{ _('Search') }}" aria-label="{{ _('Search') }}"''',
                                  '''title="{{ _('Search') }}"''')],
    "theme-switcher.html": [(f'''title="{{{{ _('{title}') }}}}"''', 'aria-hidden="true"')
                            for title in ("Light", "Dark", "System Settings")],
}


def one_search_control(app, config):
    config.html_theme_options.setdefault("navbar_persistent", [])


def visit_fold(self, node):
    """MyST-NB 1.4's ``visit_HideCellInput`` without ``aria-label="Toggle hidden content"`` on the
    summary, so that its name is the words it shows ("Show code cell source"). Upstream: none found."""
    classes = " ".join(node["classes"])
    self.body.append(f'<details class="admonition hide {classes}">\n')
    self.body.append("<summary>\n")
    self.body.append(f'<p class="collapsed admonition-title">{escape(node["prompt_show"])}</p>\n')
    self.body.append(f'<p class="expanded admonition-title">{escape(node["prompt_hide"])}</p>\n')
    self.body.append("</summary>\n")


def mend_templates(app):
    """Rewrite TEMPLATE_MENDS's templates as the Jinja loader reads them: the rest of each stays the theme's."""
    loader = getattr(app.builder, "templates", None)
    if app.builder.format != "html" or loader is None:
        return
    get_source = loader.get_source

    def mended_source(environment, template):
        source, filename, uptodate = get_source(environment, template)
        for old, new in TEMPLATE_MENDS.get(template, ()):
            if source.count(old) != 1:
                raise ExtensionError(f"html_accessibility: {filename} no longer holds {old!r}: check TEMPLATE_MENDS")
            source = source.replace(old, new)
        return source, filename, uptodate

    loader.get_source = mended_source


def setup(app):
    app.connect("config-inited", one_search_control)
    app.connect("builder-inited", mend_templates)
    app.add_node(HideCodeCellNode, override=True, html=(visit_fold, depart_HideCellInput))
    # env_version: a new version rebuilds every page of an existing build, which would keep the old markup
    return {"env_version": 1, "parallel_read_safe": True, "parallel_write_safe": True}
