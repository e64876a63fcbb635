"""What the tests share: error bounds, the mpmath reference, where the built book is, the tie records, run records."""
