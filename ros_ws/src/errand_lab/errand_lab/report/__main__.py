"""``python -m errand_lab.report``."""

from . import main

if __name__ == "__main__":
    raise SystemExit(main())
