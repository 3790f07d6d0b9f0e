"""Reading a user's TOML file: a ValueError that names the file, never a traceback."""
from __future__ import annotations

import os
import tomllib


def read_toml(path: str | os.PathLike, what: str = "config") -> dict:
    """The parsed file; ValueError '<what>: ...' if it cannot be read, is not UTF-8 or is not valid TOML."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise ValueError(f"{what}: cannot read {os.fspath(path)}: {e.strerror or e}") from None
    return parse_toml(data, f"{what}: {os.fspath(path)}")


def parse_toml(data: bytes, where: str) -> dict:
    """The parsed TOML document `data`; ValueError '<where>: ...' naming the first undecodable byte's offset."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ValueError(f"{where} is not UTF-8 text: byte 0x{data[e.start]:02x} at offset {e.start} "
                         f"({e.reason})") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"{where} is not valid TOML: {e}") from None
