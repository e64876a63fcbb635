"""grading: the autograder for the book's exercise notebooks (see README, instructor section)."""
