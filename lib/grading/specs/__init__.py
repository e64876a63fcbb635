"""One spec per exercise; the exercise ids, in the book's order."""

EXERCISES = ("ex01-rigid-bodies", "ex02-angular-velocity", "ex03-matrix-exponential", "ex04-exponential-coordinates")
