"""Reading a user's TOML file: a ValueError that names the file, never a traceback."""
from __future__ import annotations

import os
import tomllib


def read_toml(path: str | os.PathLike, what: str = "config") -> dict:
    """The parsed file; ValueError '<what>: ...' if it cannot be read or is not valid TOML."""
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except OSError as e:
        raise ValueError(f"{what}: cannot read {path}: {e}") from None
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"{what}: {path} is not valid TOML: {e}") from None
