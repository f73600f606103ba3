"""The one exception type that means "the user gave us bad input"; CLIs print it as one line."""


class InputError(Exception):
    """Bad user input (a file, an id, an option): the message names the thing and the problem."""
