"""Benchmarks, run by `make bench`: ratios against peers measured in one process, never timed tests."""
