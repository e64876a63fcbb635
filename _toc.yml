# Table of contents (Jupyter Book 1.x, jb-book format).
format: jb-book
root: intro
parts:
  - caption: Front matter
    chapters:
      - file: notation
  - caption: Chapters
    numbered: true
    chapters:
      - file: chapters/01-rigid-bodies
      - file: chapters/02-angular-velocity
      - file: chapters/03-matrix-exponential
      - file: chapters/04-exponential-coordinates
      - file: chapters/05-integrating-angular-velocity
      - file: chapters/06-composition-small-angles
      - file: chapters/07-summary
  - caption: Back matter
    chapters:
      - file: running-exercises
      - file: instructors
      - file: library
      - file: ledger
      - file: bibliography
