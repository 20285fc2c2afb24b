"""Shared command-line plumbing: an argument parser whose errors are one line and exit status 2."""

from __future__ import annotations

import argparse
import sys

EXIT_BAD_INPUT = 2


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser that reports a usage error as one line (``error: ...``) and exits with 2."""

    def error(self, message: str):  # noqa: D102 (argparse's signature)
        print(f"error: {message} (see {self.prog} --help)", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)
