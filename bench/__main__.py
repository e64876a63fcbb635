"""Run every benchmark module bench/bench_*.py (each defines main()), in name order."""

import importlib
import pkgutil

import bench


def main():
    names = sorted(m.name for m in pkgutil.iter_modules(bench.__path__) if m.name.startswith("bench_"))
    for name in names:
        print(f"\n=== {name} ===", flush=True)
        importlib.import_module(f"bench.{name}").main()


if __name__ == "__main__":
    main()
