"""``python -m boustro``: the ``boustro`` program."""

import sys

from .main import main

sys.exit(main())
