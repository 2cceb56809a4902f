"""`python -m trackedstation`: the `trackedstation` command."""

import sys

from trackedstation.cli import main

sys.exit(main())
