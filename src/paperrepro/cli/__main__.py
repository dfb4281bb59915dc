"""``python -m paperrepro.cli``: the console script."""

import sys

from paperrepro.cli import main

sys.exit(main())
