"""The one kind of error a user sees: a mistake in what they asked for, said in one line."""


class UserError(Exception):
    """A mistake in the command line, a file or a value: the command prints the message alone
    (no traceback) and exits with status 2."""
