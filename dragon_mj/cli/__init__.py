"""The command lines, thin: parse the flags, call the layers below, print, exit with a status.

Stdlib-only at import (each command's entry point imports :mod:`.startup` before anything heavy).
"""
