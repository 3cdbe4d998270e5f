"""``python -m errand_lab.report``."""

from . import main

raise SystemExit(main())
