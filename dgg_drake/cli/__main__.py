"""`python -m dgg_drake.cli` is `dgg-drake`."""

import sys

from dgg_drake.cli import main

sys.exit(main())
