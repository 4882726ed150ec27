"""`python -m grainbreak.cli ...`: the same as the `grainbreak` command."""

import sys

from .commands import main

sys.exit(main())
