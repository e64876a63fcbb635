"""booktie: tie the display equations of a MyST book, as the reader sees them, to the checks that derive them.

A chapter derives a result in a code cell and calls :func:`booktie.checks.tie` with the label of
the display it proves; the display's TeX is read from the book (:mod:`booktie.sources`), parsed
(:mod:`booktie.syntax`, grammar ``tex.lark``), read into SymPy (:mod:`booktie.reader`, with the
notation the book registers) and compared side by side (:mod:`booktie.tie`). The tie is recorded
in the notebook (:mod:`booktie.records`), hidden from the reader (:mod:`booktie.renderer`), tied
again in every build (:mod:`booktie.sphinx`), and its display can be mutated to show that a typo
fails (:mod:`booktie.mutate`).

Importing this package imports nothing else: MyST-NB loads :mod:`booktie.renderer` in every build.
"""
