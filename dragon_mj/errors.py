"""The base of every error a user can fix by changing the input.

The command-line tools print such an error's message as one line and exit
with status 2; any other exception is a bug and keeps its traceback.
"""


class DragonError(Exception):
    """An input (model, scenario, flag) the program cannot work with; the message says which and why."""
