"""``python -m iwmlib``: the ``iwm`` command line."""

import sys

from .cli import main

sys.exit(main())
