"""Motion Doodles from a checkout: `python main.py [COMMAND ...]`.

The command line itself is doodles/cli.py, so that an installed wheel runs the same code
as `motion-doodles` (pyproject's [project.scripts]); this file only starts it.
"""

import sys

from doodles.cli import main

if __name__ == "__main__":
    sys.exit(main())
