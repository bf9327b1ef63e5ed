"""``python -m mkt.cases ARGS`` = ``mkt case ARGS``."""
import sys

from ..cli import main

sys.exit(main(["case", *sys.argv[1:]]))
