# Table of contents (Jupyter Book 1.x, jb-book format).
format: jb-book
root: intro
parts:
  - caption: Chapters
    numbered: true
    chapters:
      - file: chapters/01-rigid-bodies
  - caption: Back matter
    chapters:
      - file: bibliography
