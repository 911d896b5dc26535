"""Where the repository is: the tools run from a checkout (the set-up installs this package into
.venv in editable mode), and their defaults (build/, out/, data/) are the repository's folders."""
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
